#pragma once
// A remeshed copy of an avatar for the auto-placement tests and benchmark: Loop-subdivided by
// OpenMesh (other density), its vertices shuffled (other order), the texture kept. Loop
// subdivision is linear in the vertex data, so running the same subdivider on a copy whose
// points are the texture coordinates gives the subdivided texture coordinates of the same
// topology (core/rig's loopSubdivide drops them).

#include "core/mesh/avatar_mesh.h"
#include "core/rig/subdivide_mesh.h"

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

namespace fc::test {

inline AvatarMesh remeshedCopy(const AvatarMesh& in, int levels, unsigned seed) {
  const AvatarMesh sub = loopSubdivide(in, levels);
  AvatarMesh uvMesh = in;
  if (in.hasTexCoords)
    for (const auto vh : uvMesh.mesh.vertices()) {
      const auto t = in.mesh.texcoord2D(vh);
      uvMesh.mesh.set_point(vh, TriMesh::Point(t[0], t[1], 0));
    }
  const AvatarMesh uvSub = loopSubdivide(uvMesh, levels);

  const int n = sub.vertexCount();
  std::vector<int> order(static_cast<size_t>(n));  // new index → old index
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(seed));
  std::vector<int> where(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) where[size_t(order[size_t(i)])] = i;

  AvatarMesh out;
  out.sourcePath = in.sourcePath;
  out.texturePath = in.texturePath;
  out.hasTexCoords = in.hasTexCoords;
  std::vector<TriMesh::VertexHandle> vh;
  for (int i = 0; i < n; ++i) {
    const auto old = sub.mesh.vertex_handle(unsigned(order[size_t(i)]));
    vh.push_back(out.mesh.add_vertex(sub.mesh.point(old)));
    const auto uv = uvSub.mesh.point(uvSub.mesh.vertex_handle(unsigned(order[size_t(i)])));
    out.mesh.set_texcoord2D(vh.back(), TriMesh::TexCoord2D(float(uv[0]), float(uv[1])));
  }
  for (const auto f : sub.mesh.faces()) {
    std::vector<TriMesh::VertexHandle> c;
    for (const auto v : sub.mesh.fv_range(f)) c.push_back(vh[size_t(where[size_t(v.idx())])]);
    out.mesh.add_face(c);
  }
  out.mesh.update_normals();
  return out;
}

}  // namespace fc::test
