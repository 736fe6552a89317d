#include "core/track/motion_jacobian.h"

namespace fc {

Eigen::Vector2d projectMoved(const Eigen::Vector3d& X, const MotionParams& mu, const PinholeCamera& cam) {
  const double x = X.x(), y = X.y(), z = X.z();
  const double wx = mu[0], wy = mu[1], wz = mu[2];
  const double denom = -x * wy + y * wx + z + mu[5];
  return {cam.fx * (x - y * wz + z * wy + mu[3]) / denom + cam.cx,
          cam.fy * (x * wz + y - z * wx + mu[4]) / denom + cam.cy};
}

ProjectionJacobian projectionJacobian(const Eigen::Vector3d& X, double fx, double fy) {
  const double x = X.x(), y = X.y(), z = X.z();
  const double iz2 = 1.0 / (z * z);
  ProjectionJacobian j;
  j.row(0) << -x * y, x * x + z * z, -y * z, z, 0, -x;
  j.row(1) << -(y * y + z * z), x * y, x * z, 0, z, -y;
  j.row(0) *= fx * iz2;
  j.row(1) *= fy * iz2;
  return j;
}

HeadPose motionToPose(const MotionParams& mu) {
  HeadPose p;
  const Eigen::Vector3d w = mu.head<3>();
  const double angle = w.norm();
  if (angle > 1e-15) p.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle));
  p.translation = mu.tail<3>();
  return p;
}

}  // namespace fc
