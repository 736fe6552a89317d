// The motion transfer (core/clone/model_motion_transfer.h): a tracker's rigid motion of its
// model surface, turned into the motion of another surface seen through the same pixels.
#include "core/clone/model_motion_transfer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fc {
namespace {

const PinholeCamera kCam = PinholeCamera::forImage(640, 480);

// Points of a model surface at the neutral frame (head frame = camera frame moved to
// `centre`), and the face points behind the same pixels, `depthMm` further along each ray.
struct Surfaces {
  std::vector<Eigen::Vector3d> model, face;
};

Surfaces surfacesAlongRays(const Eigen::Vector3d& centre, double depthMm) {
  Surfaces s;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) {
      const Eigen::Vector3d m = centre + Eigen::Vector3d(8.0 * i, 10.0 * j, -60 + 0.3 * i * i);
      s.model.push_back(m - centre);
      s.face.push_back(m + depthMm * m.normalized() - centre);  // same ray from the camera centre
    }
  return s;
}

double meanImageDistance(const Surfaces& s, const HeadPose& modelPose, const HeadPose& facePose) {
  double sum = 0;
  for (size_t i = 0; i < s.model.size(); ++i)
    sum += (kCam.project(modelPose.apply(s.model[i])) - kCam.project(facePose.apply(s.face[i]))).norm();
  return sum / double(s.model.size());
}

TEST(ModelMotionTransfer, SameSurfaceKeepsThePose) {
  const Eigen::Vector3d centre(10, -5, 600);
  const Surfaces s = surfacesAlongRays(centre, 0);
  const ModelMotionTransfer t(s.model, s.face, kCam);
  const HeadPose p = HeadPose::fromEuler({20, -5, 3}, centre + Eigen::Vector3d(4, 2, -10));
  const HeadPose q = t.facePose(p);
  EXPECT_LT(rotationErrorDeg(p, q), 1e-9);
  EXPECT_LT((p.translation - q.translation).norm(), 1e-6);
}

// A deeper face turned like the model: its points must move, in the image, where the model's
// went. The tracker's pose as it is misses by ω × depth; the transferred one by far less.
TEST(ModelMotionTransfer, DeeperFaceFollowsTheModelsImageMotion) {
  const Eigen::Vector3d centre(0, 0, 600);
  const Surfaces s = surfacesAlongRays(centre, 25);
  const ModelMotionTransfer t(s.model, s.face, kCam);
  const HeadPose neutral{Eigen::Quaterniond::Identity(), centre};
  EXPECT_LT(meanImageDistance(s, neutral, t.facePose(neutral)), 1e-6);  // neutral: same pixels
  const HeadPose turned = HeadPose::fromEuler({30, 0, 0}, centre);
  const double before = meanImageDistance(s, turned, turned);
  const double after = meanImageDistance(s, turned, t.facePose(turned));
  EXPECT_GT(before, 10.0);  // ≈ sin 30° × 25 mm at f/Z ≈ 1.07 px/mm
  EXPECT_LT(after, 0.15 * before);
  EXPECT_LT(rotationErrorDeg(turned, t.facePose(turned)), 1e-9);  // the rotation is the tracker's
}

TEST(ModelMotionTransfer, TooFewPairsLeaveThePoseAlone) {
  const ModelMotionTransfer none;
  const HeadPose p = HeadPose::fromEuler({10, 0, 0}, Eigen::Vector3d(0, 0, 500));
  EXPECT_TRUE(none.empty());
  EXPECT_LT((none.facePose(p).translation - p.translation).norm(), 1e-12);
}

}  // namespace
}  // namespace fc
