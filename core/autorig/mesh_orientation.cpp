#include "core/autorig/mesh_orientation.h"

#include <cmath>

namespace fc {

std::string MeshOrientation::facingName() const {
  const char* axes = "XYZ";
  Eigen::Index i = 0;
  facing.cwiseAbs().maxCoeff(&i);
  return std::string(facing(i) >= 0 ? "+" : "-") + axes[i];
}

Eigen::Matrix3d MeshOrientation::frontalRotation() const {
  const Eigen::Matrix3d d = Eigen::Vector3d(1, -1, -1).asDiagonal();
  const Eigen::Vector3d a = (d * facing).normalized();
  const Eigen::Vector3d u = (d * up - (d * up).dot(a) * a).normalized();
  // Rows: where the camera's x, y (down) and z (forward) axes come from in the head frame.
  // The face must look toward −z and its top toward −y; x completes a right-handed frame.
  Eigen::Matrix3d r;
  r.row(0) = u.cross(a);
  r.row(1) = -u;
  r.row(2) = -a;
  const double roll = rollDeg * M_PI / 180.0;
  return Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix() * r;
}

const std::vector<MeshOrientation>& axisOrientations() {
  static const std::vector<MeshOrientation> all = {
      {{0, 0, 1}, {0, 1, 0}, 0},  {{0, 0, -1}, {0, 1, 0}, 0}, {{1, 0, 0}, {0, 1, 0}, 0},
      {{-1, 0, 0}, {0, 1, 0}, 0}, {{0, 1, 0}, {0, 0, -1}, 0}, {{0, -1, 0}, {0, 0, 1}, 0},
  };
  return all;
}

}  // namespace fc
