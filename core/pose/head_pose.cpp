#include "core/pose/head_pose.h"

#include <algorithm>
#include <cmath>

namespace fc {
namespace {
constexpr double kDeg = M_PI / 180.0;
}

HeadPose HeadPose::inverse() const {
  HeadPose inv;
  inv.rotation = rotation.conjugate();
  inv.translation = -(inv.rotation * translation);
  return inv;
}

HeadPose HeadPose::operator*(const HeadPose& rhs) const {
  HeadPose out;
  out.rotation = (rotation * rhs.rotation).normalized();
  out.translation = rotation * rhs.translation + translation;
  return out;
}

HeadPose HeadPose::fromEuler(const EulerDeg& e, const Eigen::Vector3d& t) {
  HeadPose p;
  p.rotation = Eigen::AngleAxisd(e.yaw * kDeg, Eigen::Vector3d::UnitY()) *
               Eigen::AngleAxisd(e.pitch * kDeg, Eigen::Vector3d::UnitX()) *
               Eigen::AngleAxisd(e.roll * kDeg, Eigen::Vector3d::UnitZ());
  p.translation = t;
  return p;
}

EulerDeg HeadPose::euler() const {
  // R = Ry(a) Rx(b) Rz(c):  R(1,2) = -sin b;  R(0,2) = sin a cos b;  R(2,2) = cos a cos b;
  //                          R(1,0) = cos b sin c;  R(1,1) = cos b cos c.
  const Eigen::Matrix3d r = R();
  EulerDeg e;
  const double sb = std::clamp(-r(1, 2), -1.0, 1.0);
  e.pitch = std::asin(sb) / kDeg;
  if (std::abs(sb) < 0.999999) {
    e.yaw = std::atan2(r(0, 2), r(2, 2)) / kDeg;
    e.roll = std::atan2(r(1, 0), r(1, 1)) / kDeg;
  } else {  // gimbal lock: put everything in yaw
    e.yaw = std::atan2(-r(2, 0), r(0, 0)) / kDeg;
    e.roll = 0;
  }
  return e;
}

PinholeCamera PinholeCamera::forImage(int width, int height, double focalPx) {
  PinholeCamera c;
  c.width = width;
  c.height = height;
  c.fx = c.fy = focalPx > 0 ? focalPx : double(width);
  c.cx = width / 2.0;
  c.cy = height / 2.0;
  return c;
}

double rotationErrorDeg(const HeadPose& a, const HeadPose& b) {
  return Eigen::AngleAxisd(a.rotation.conjugate() * b.rotation).angle() / kDeg;
}

}  // namespace fc
