#include "core/mesh/check_connectivity.h"

namespace fc {

std::string connectivityProblem(const TriMesh& m) {
  const int nh = int(m.n_halfedges()), nv = int(m.n_vertices()), nf = int(m.n_faces());
  const auto validH = [&](OpenMesh::HalfedgeHandle h) { return h.idx() >= 0 && h.idx() < nh; };
  const auto validV = [&](OpenMesh::VertexHandle v) { return v.idx() >= 0 && v.idx() < nv; };
  const auto at = [](const char* what, int i) { return std::string(what) + " " + std::to_string(i); };
  // Opposites are implicit (h ^ 1) in OpenMesh's array kernel, so from_vertex is always defined
  // once every to_vertex is valid: check those first.
  for (int i = 0; i < nh; ++i)
    if (!validV(m.to_vertex_handle(OpenMesh::HalfedgeHandle(i)))) return at("halfedge", i) + " ends at no vertex";
  for (int i = 0; i < nh; ++i) {
    const OpenMesh::HalfedgeHandle h(i);
    const auto next = m.next_halfedge_handle(h);
    if (!validH(next)) return at("halfedge", i) + " has no next halfedge";
    if (m.prev_halfedge_handle(next) != h) return at("halfedge", i) + ": next and prev disagree";
    if (m.from_vertex_handle(next) != m.to_vertex_handle(h)) return at("halfedge", i) + ": next does not start where it ends";
    const auto f = m.face_handle(h);
    if (f.idx() < -1 || f.idx() >= nf) return at("halfedge", i) + " names a face the mesh does not have";
    if (m.face_handle(next) != f) return at("halfedge", i) + ": next belongs to another face";
  }
  for (int i = 0; i < nf; ++i) {
    const OpenMesh::FaceHandle f(i);
    const auto h0 = m.halfedge_handle(f);
    if (!validH(h0) || m.face_handle(h0) != f) return at("face", i) + " has no halfedge of its own";
    auto h = h0;
    int sides = 0;
    do {
      h = m.next_halfedge_handle(h);
      ++sides;
    } while (h != h0 && sides <= 3);
    if (sides != 3) return at("face", i) + " is not a closed triangle";
  }
  for (int i = 0; i < nv; ++i) {
    const OpenMesh::VertexHandle v(i);
    const auto h = m.halfedge_handle(v);
    if (h.idx() == -1) continue;  // isolated vertex
    if (!validH(h) || m.from_vertex_handle(h) != v) return at("vertex", i) + ": its halfedge does not leave it";
  }
  return {};
}

}  // namespace fc
