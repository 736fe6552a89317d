#include "core/pose/head_pose.h"

#include <gtest/gtest.h>

namespace fc {
namespace {

TEST(HeadPose, EulerRoundTrip) {
  for (double y : {-45.0, -10.0, 0.0, 30.0})
    for (double p : {-30.0, 0.0, 20.0})
      for (double r : {-30.0, 5.0, 30.0}) {
        const EulerDeg e = HeadPose::fromEuler({y, p, r}).euler();
        EXPECT_NEAR(e.yaw, y, 1e-9);
        EXPECT_NEAR(e.pitch, p, 1e-9);
        EXPECT_NEAR(e.roll, r, 1e-9);
      }
}

TEST(HeadPose, PositiveYawTurnsNoseTowardImageRight) {
  // The nose points at the camera: -z in the head frame. Positive yaw about +y (down)...
  const Eigen::Vector3d nose(0, 0, -1);
  const Eigen::Vector3d turned = HeadPose::fromEuler({20, 0, 0}).R() * nose;
  EXPECT_LT(turned.x(), 0);  // ...moves it toward -x, the image's left (right-handed about +y).
}

TEST(HeadPose, InverseAndCompose) {
  const HeadPose a = HeadPose::fromEuler({10, -5, 3}, {1, 2, 500});
  const HeadPose id = a * a.inverse();
  EXPECT_NEAR(id.translation.norm(), 0, 1e-9);
  EXPECT_NEAR(rotationErrorDeg(id, HeadPose{}), 0, 1e-6);
  const Eigen::Vector3d x(3, -4, 5);
  EXPECT_NEAR((a.inverse().apply(a.apply(x)) - x).norm(), 0, 1e-9);
}

TEST(PinholeCamera, DefaultFocalIsImageWidth) {
  const auto c = PinholeCamera::forImage(640, 480);
  EXPECT_EQ(c.fx, 640);
  EXPECT_EQ(c.cx, 320);
  EXPECT_EQ(c.cy, 240);
  const auto uv = c.project({0, 0, 1000});
  EXPECT_DOUBLE_EQ(uv.x(), 320);
}

}  // namespace
}  // namespace fc
