#include "core/mesh/avatar_mesh.h"

#include <stdexcept>

namespace fc {

Positions AvatarMesh::positions() const {
  Positions p(vertexCount(), 3);
  for (auto v : mesh.vertices()) {
    const auto& q = mesh.point(v);
    p.row(v.idx()) << q[0], q[1], q[2];
  }
  return p;
}

void AvatarMesh::setPositions(const Positions& p) {
  if (p.rows() != vertexCount())
    throw std::invalid_argument("AvatarMesh::setPositions: row count differs from vertex count");
  for (auto v : mesh.vertices()) {
    const int i = v.idx();
    mesh.set_point(v, TriMesh::Point(float(p(i, 0)), float(p(i, 1)), float(p(i, 2))));
  }
  mesh.update_normals();
}

Eigen::AlignedBox3d AvatarMesh::bounds() const {
  Eigen::AlignedBox3d box;
  for (auto v : mesh.vertices()) {
    const auto& q = mesh.point(v);
    box.extend(Eigen::Vector3d(q[0], q[1], q[2]));
  }
  return box;
}

}  // namespace fc
