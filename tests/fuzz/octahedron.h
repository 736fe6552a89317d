#pragma once
// The seeds' mesh: a closed octahedron with texture coordinates (6 vertices, 8 faces, every
// edge shared twice). make_seeds writes it in every format and makes its rigs; the
// configuration target matches rigs against it.
#include "core/mesh/avatar_mesh.h"

#include <vector>

namespace fc::fuzz {

inline AvatarMesh octahedron() {
  AvatarMesh m;
  const float c[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<TriMesh::VertexHandle> v;
  for (const auto& p : c) {
    v.push_back(m.mesh.add_vertex({p[0], p[1], p[2]}));
    m.mesh.set_texcoord2D(v.back(), {0.5f + 0.5f * p[0], 0.5f + 0.5f * p[1]});
  }
  const int f[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (const auto& t : f) m.mesh.add_face(v[size_t(t[0])], v[size_t(t[1])], v[size_t(t[2])]);
  m.hasTexCoords = true;
  return m;
}

}  // namespace fc::fuzz
