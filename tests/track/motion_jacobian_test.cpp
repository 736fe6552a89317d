// Eq. (5) against a numerical derivative of eq. (4), and the small-motion model against the
// project's rotation convention (core/pose): the signs must agree or the tracker turns the
// wrong way.
#include "core/track/motion_jacobian.h"

#include <gtest/gtest.h>

#include <random>

namespace fc {
namespace {

TEST(MotionJacobian, AnalyticMatchesCentralDifferences) {
  const PinholeCamera cam = PinholeCamera::forImage(640, 480);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> xy(-120, 120), z(300, 900);
  double worst = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d X(xy(rng), xy(rng), z(rng));
    const ProjectionJacobian J = projectionJacobian(X, cam.fx, cam.fy);
    for (int p = 0; p < 6; ++p) {
      const double h = p < 3 ? 1e-6 : 1e-4;  // rad / mm
      MotionParams plus = MotionParams::Zero(), minus = MotionParams::Zero();
      plus[p] = h, minus[p] = -h;
      const Eigen::Vector2d num = (projectMoved(X, plus, cam) - projectMoved(X, minus, cam)) / (2 * h);
      const double scale = std::max(1.0, J.col(p).norm());
      worst = std::max(worst, (num - J.col(p)).norm() / scale);
    }
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(MotionJacobian, SmallMotionAgreesWithTheExactRigidMotion) {
  const PinholeCamera cam = PinholeCamera::forImage(640, 480);
  const Eigen::Vector3d X(40, -30, 520);
  MotionParams mu;
  mu << 2e-3, -1e-3, 3e-3, 0.5, -0.4, 1.0;
  const Eigen::Vector2d exact = cam.project(motionToPose(mu).apply(X));
  // Eq. (4) drops second-order terms: agreement to ~|w|² · f.
  EXPECT_LT((projectMoved(X, mu, cam) - exact).norm(), 0.01);
}

TEST(MotionJacobian, RotationParametersFollowTheHeadPoseEulerConvention) {
  // A small positive wy must be a small positive yaw (HeadPose: about +y), wx pitch, wz roll.
  const double a = 0.01;
  for (int axis = 0; axis < 3; ++axis) {
    MotionParams mu = MotionParams::Zero();
    mu[axis] = a;
    const EulerDeg e = motionToPose(mu).euler();
    const double expected = a * 180 / M_PI;
    EXPECT_NEAR(axis == 1 ? e.yaw : axis == 0 ? e.pitch : e.roll, expected, 1e-9) << "axis " << axis;
  }
}

}  // namespace
}  // namespace fc
