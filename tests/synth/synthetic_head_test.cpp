#include "core/synth/synthetic_head.h"

#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace fc {
namespace {

constexpr int kNoseTip = 1;         // MediaPipe landmark indices (resources/avatars/astronaut_face/landmarks.json)
constexpr int kChin = 152;
constexpr int kBetweenEyes = 168;
constexpr int kRightEyeOuter = 33;  // the subject's right: image left in a frontal view
constexpr int kLeftEyeOuter = 263;

class AstronautHead : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { head = new SyntheticHead(loadAvatarMesh(builtinAvatarPath("astronaut_face"))); }
  static void TearDownTestSuite() { delete head; head = nullptr; }
  static SyntheticHead* head;
  PinholeCamera camera = PinholeCamera::forImage(640, 480);
};
SyntheticHead* AstronautHead::head = nullptr;

TEST_F(AstronautHead, KeepsMillimetreUnitsAndCentresOnTheBoundingBox) {
  EXPECT_EQ(head->frame().mmPerUnit, 1.0);
  const Positions h = head->headVertices(nullptr);
  const Eigen::Vector3d lo = h.colwise().minCoeff(), hi = h.colwise().maxCoeff();
  EXPECT_LT((lo + hi).norm(), 1e-9) << "origin at the bounding-box centre";
  EXPECT_NEAR((h.row(kRightEyeOuter) - h.row(kLeftEyeOuter)).norm(), 90.0, 0.01);
}

TEST_F(AstronautHead, HeadFrameIsOpenCvLike) {
  const Positions h = head->headVertices(nullptr);
  // Face toward the camera = −z: the nose is in front of the eyes.
  EXPECT_LT(h(kNoseTip, 2), h(kBetweenEyes, 2) - 10);
  // y down: the chin is below the eyes; x right: the subject's right eye is at image left.
  EXPECT_GT(h(kChin, 1), h(kBetweenEyes, 1) + 50);
  EXPECT_LT(h(kRightEyeOuter, 0), h(kLeftEyeOuter, 0) - 80);
}

TEST_F(AstronautHead, ChangeOfFrameRoundTrips) {
  const Eigen::Vector3d m(12.5, -40.25, 7.0);
  EXPECT_LT((head->frame().toMesh(head->frame().toHead(m)) - m).norm(), 1e-12);
}

TEST_F(AstronautHead, PositiveYawTurnsTheNoseTowardImageLeft) {
  // The core/pose convention, seen through the mesh → head change of frame.
  const HeadPose front = head->frontalPose(camera);
  HeadPose turned = front;
  turned.rotation = HeadPose::fromEuler({30, 0, 0}).rotation;
  const ImagePoints a = head->projectVertices(nullptr, front, camera);
  const ImagePoints b = head->projectVertices(nullptr, turned, camera);
  EXPECT_LT(b(kNoseTip, 0), a(kNoseTip, 0) - 20);
}

TEST_F(AstronautHead, DefaultDistanceFillsTheRequestedShareOfTheFrame) {
  const ImagePoints uv = head->projectVertices(nullptr, head->frontalPose(camera), camera);
  const double height = uv.col(1).maxCoeff() - uv.col(1).minCoeff();
  // Perspective makes the nearest points a little larger than the bounding-box estimate.
  EXPECT_NEAR(height / camera.height, 0.45, 0.05);
  const Eigen::Vector2d centre = 0.5 * (uv.colwise().minCoeff() + uv.colwise().maxCoeff()).transpose();
  EXPECT_NEAR(centre.x(), camera.cx, 15);
  EXPECT_NEAR(centre.y(), camera.cy, 15);
}

TEST_F(AstronautHead, ProjectionIsThePinholeOfTheCameraFrameVertices) {
  const HeadPose pose = HeadPose::fromEuler({10, -20, 5}, Eigen::Vector3d(15, -5, 520));
  const Positions c = head->cameraVertices(nullptr, pose);
  const ImagePoints uv = head->projectVertices(nullptr, pose, camera);
  for (const int v : {kNoseTip, kChin, kLeftEyeOuter}) {
    const Eigen::Vector3d expect = pose.apply(head->frame().toHead(head->restVertices().row(v).transpose()));
    EXPECT_LT((c.row(v).transpose() - expect).norm(), 1e-9);
    EXPECT_NEAR(uv(v, 0), camera.fx * expect.x() / expect.z() + camera.cx, 1e-9);
    EXPECT_NEAR(uv(v, 1), camera.fy * expect.y() / expect.z() + camera.cy, 1e-9);
  }
}

TEST_F(AstronautHead, DeformedVerticesMoveOnlyTheirProjection) {
  Positions moved = head->restVertices();
  moved(kChin, 1) -= 10.0;  // mesh +Y is up: the chin drops
  const HeadPose pose = head->frontalPose(camera);
  const ImagePoints rest = head->projectVertices(nullptr, pose, camera);
  const ImagePoints deformed = head->projectVertices(&moved, pose, camera);
  EXPECT_GT(deformed(kChin, 1), rest(kChin, 1) + 5);
  EXPECT_EQ(deformed(kNoseTip, 1), rest(kNoseTip, 1)) << "the head origin stays where the rest mesh put it";
  Positions wrong(3, 3);
  EXPECT_THROW(head->headVertices(&wrong), std::invalid_argument);
}

TEST_F(AstronautHead, SilhouetteCoversTheProjectedVertices) {
  const HeadPose pose = HeadPose::fromEuler({-25, 10, 0}, Eigen::Vector3d(0, 0, 480));
  const cv::Mat mask = head->silhouette(nullptr, pose, camera);
  const ImagePoints uv = head->projectVertices(nullptr, pose, camera);
  for (const int v : {kNoseTip, kBetweenEyes, kChin}) EXPECT_EQ(mask.at<uchar>(cvRound(uv(v, 1)), cvRound(uv(v, 0))), 255);
  EXPECT_EQ(mask.at<uchar>(2, 2), 0);
  const cv::Rect box = cv::boundingRect(mask);
  EXPECT_NEAR(box.x, uv.col(0).minCoeff(), 1.0);
  EXPECT_NEAR(box.x + box.width - 1, uv.col(0).maxCoeff(), 1.0);
}

TEST(SuzanneHead, UnitSizedMeshIsScaledToAHeadWidth) {
  const SyntheticHead head(loadAvatarMesh(builtinAvatarPath("suzanne")));
  EXPECT_NEAR(head.extentMm().x(), kDefaultHeadWidthMm, 1e-9);
  EXPECT_GT(head.frame().mmPerUnit, 40);
  const SyntheticHead forced(loadAvatarMesh(builtinAvatarPath("suzanne")), 120.0);
  EXPECT_NEAR(forced.extentMm().x(), 120.0, 1e-9);
}

}  // namespace
}  // namespace fc
