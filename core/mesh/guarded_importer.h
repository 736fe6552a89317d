#pragma once
// OpenMesh's importer with the checks its readers leave out. The OBJ reader hands
// texture coordinates to `VertexHandle(index-1)` for any index a face line names, and the
// stock importer writes them there unchecked: a face naming a vertex the file does not
// have wrote past the end of the texcoord array (found by tests/fuzz/fuzz_mesh_obj).
// Declared element counts go to reserve() unchecked too, so a 40-byte PLY header claiming
// four billion vertices asked for gigabytes before reading one. This importer ignores
// writes to handles that do not exist (and counts them, so the loader can refuse the
// file), and never reserves more than the file could possibly hold.
#include "core/mesh/avatar_mesh.h"

#include <OpenMesh/Core/IO/importer/ImporterT.hh>

#include <algorithm>
#include <cstdint>

namespace fc {

class GuardedImporter : public OpenMesh::IO::ImporterT<TriMesh> {
  using Base = OpenMesh::IO::ImporterT<TriMesh>;
  using Vh = OpenMesh::VertexHandle;
  using Fh = OpenMesh::FaceHandle;
  using FaceHandle = OpenMesh::FaceHandle;
  using HalfedgeHandle = OpenMesh::HalfedgeHandle;

 public:
  GuardedImporter(TriMesh& mesh, std::uintmax_t fileBytes) : Base(mesh), mesh_(mesh), fileBytes_(fileBytes) {}

  // Writes aimed at a vertex or face the file never defined, plus faces naming one.
  std::size_t badReferences() const { return bad_; }

  void reserve(unsigned int nV, unsigned int nE, unsigned int nF) override {
    // The smallest vertex any format can store is a few bytes ("0 0 0\n" is 6), a face no less.
    const auto cap = static_cast<unsigned int>(std::min<std::uintmax_t>(fileBytes_ / 6, 1u << 30));
    Base::reserve(std::min(nV, cap), std::min(nE, 3 * cap), std::min(nF, cap));
  }

  FaceHandle add_face(const VHandles& indices) override {
    for (auto v : indices)
      if (!mesh_.is_valid_handle(v)) return countBad<FaceHandle>();
    // add_face starts from each corner's outgoing halfedge: one the file set to a halfedge that
    // does not exist (an OM topology chunk, finding #27) makes OpenMesh assert.
    for (auto v : indices) {
      const HalfedgeHandle h = mesh_.halfedge_handle(v);
      if (h.is_valid() && !mesh_.is_valid_handle(h)) return countBad<FaceHandle>();
    }
    return Base::add_face(indices);
  }

  // The OM reader rebuilds the halfedge structure from the file's own indices. Only the
  // handle that is written *at* must exist now; the stored value may name a face or
  // halfedge that comes later in the file (connectivityProblem() checks those at the end).
  void set_halfedge(Vh v, HalfedgeHandle h) override { if (ok(v)) Base::set_halfedge(v, h); }
  void set_next(HalfedgeHandle h, HalfedgeHandle next) override { if (ok(h) && ok(next)) Base::set_next(h, next); }
  void set_face(HalfedgeHandle h, Fh f) override { if (ok(h)) Base::set_face(h, f); }
  void set_texcoord(HalfedgeHandle h, const OpenMesh::Vec2f& t) override { if (ok(h)) Base::set_texcoord(h, t); }
  void set_texcoord(HalfedgeHandle h, const OpenMesh::Vec3f& t) override { if (ok(h)) Base::set_texcoord(h, t); }
  void set_status(HalfedgeHandle h, const OpenMesh::Attributes::StatusInfo& s) override { if (ok(h)) Base::set_status(h, s); }
  void set_status(OpenMesh::EdgeHandle e, const OpenMesh::Attributes::StatusInfo& s) override { if (ok(e)) Base::set_status(e, s); }
  void set_color(OpenMesh::EdgeHandle e, const OpenMesh::Vec4uc& c) override { if (ok(e)) Base::set_color(e, c); }
  void set_color(OpenMesh::EdgeHandle e, const OpenMesh::Vec3uc& c) override { if (ok(e)) Base::set_color(e, c); }
  void set_color(OpenMesh::EdgeHandle e, const OpenMesh::Vec4f& c) override { if (ok(e)) Base::set_color(e, c); }
  void set_color(OpenMesh::EdgeHandle e, const OpenMesh::Vec3f& c) override { if (ok(e)) Base::set_color(e, c); }

  void set_point(Vh v, const OpenMesh::Vec3f& p) override { if (ok(v)) Base::set_point(v, p); }
  void set_normal(Vh v, const OpenMesh::Vec3f& n) override { if (ok(v)) Base::set_normal(v, n); }
  void set_normal(Vh v, const OpenMesh::Vec3d& n) override { if (ok(v)) Base::set_normal(v, n); }
  void set_color(Vh v, const OpenMesh::Vec4uc& c) override { if (ok(v)) Base::set_color(v, c); }
  void set_color(Vh v, const OpenMesh::Vec3uc& c) override { if (ok(v)) Base::set_color(v, c); }
  void set_color(Vh v, const OpenMesh::Vec4f& c) override { if (ok(v)) Base::set_color(v, c); }
  void set_color(Vh v, const OpenMesh::Vec3f& c) override { if (ok(v)) Base::set_color(v, c); }
  void set_texcoord(Vh v, const OpenMesh::Vec2f& t) override { if (ok(v)) Base::set_texcoord(v, t); }
  void set_texcoord(Vh v, const OpenMesh::Vec3f& t) override { if (ok(v)) Base::set_texcoord(v, t); }
  void set_status(Vh v, const OpenMesh::Attributes::StatusInfo& s) override { if (ok(v)) Base::set_status(v, s); }
  void set_normal(Fh f, const OpenMesh::Vec3f& n) override { if (ok(f)) Base::set_normal(f, n); }
  void set_normal(Fh f, const OpenMesh::Vec3d& n) override { if (ok(f)) Base::set_normal(f, n); }
  void set_color(Fh f, const OpenMesh::Vec3uc& c) override { if (ok(f)) Base::set_color(f, c); }
  void set_color(Fh f, const OpenMesh::Vec4uc& c) override { if (ok(f)) Base::set_color(f, c); }
  void set_color(Fh f, const OpenMesh::Vec3f& c) override { if (ok(f)) Base::set_color(f, c); }
  void set_color(Fh f, const OpenMesh::Vec4f& c) override { if (ok(f)) Base::set_color(f, c); }
  void set_status(Fh f, const OpenMesh::Attributes::StatusInfo& s) override { if (ok(f)) Base::set_status(f, s); }
  void set_face_texindex(Fh f, int id) override { if (ok(f)) Base::set_face_texindex(f, id); }

 private:
  template <class H>
  bool ok(H h) {
    if (mesh_.is_valid_handle(h)) return true;
    ++bad_;
    return false;
  }
  template <class H>
  H countBad() {
    ++bad_;
    return H();
  }

  TriMesh& mesh_;  // ImporterT keeps its own reference private
  std::uintmax_t fileBytes_;
  std::size_t bad_ = 0;
};

}  // namespace fc
