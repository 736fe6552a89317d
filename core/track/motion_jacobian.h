#pragma once
// The motion model of the paper's eqs. (3)–(5): a head point X (camera frame) moves by the
// small rigid motion mu = [wx, wy, wz, tx, ty, tz] as X' = X + w × X + T (eq. 3 with the
// small-angle R = I + [w]x) and projects through the pinhole (eq. 4).

#include "core/pose/head_pose.h"

#include <Eigen/Core>

namespace fc {

using MotionParams = Eigen::Matrix<double, 6, 1>;  // [wx, wy, wz (rad), tx, ty, tz (mm)]
using ProjectionJacobian = Eigen::Matrix<double, 2, 6>;

// Eq. (4): pixel of camera point X after the small motion mu (small-angle rotation).
Eigen::Vector2d projectMoved(const Eigen::Vector3d& X, const MotionParams& mu, const PinholeCamera& cam);

// Eq. (5): d pixel / d mu at mu = 0 for camera point X (the analytic Jacobian).
ProjectionJacobian projectionJacobian(const Eigen::Vector3d& X, double fx, double fy);

// The rigid motion mu as a pose increment (the exact rotation exp([w]x), so repeated
// Gauss–Newton updates stay on the rotation group): X' = R(w) X + T.
HeadPose motionToPose(const MotionParams& mu);

}  // namespace fc
