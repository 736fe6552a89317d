// The software renderer against the core geometry (no GPU, no display): the face is drawn
// where projectVertices says, shaded by the scene's light, hidden vertices are reported
// hidden, and it draws a different picture of the same face than a flat texture copy would.
#include "core/synth/raster_synthetic_renderer.h"

#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"

#include "tests/support/face_mask.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace fc {
namespace {

using test::faceMask;
using test::maskIoU;

constexpr int kNoseTip = 1, kEyeOuterR = 33, kEyeOuterL = 263;  // MediaPipe indices

class RasterAstronaut : public ::testing::Test {
 protected:
  RasterAstronaut() : renderer(loadAvatarMesh(builtinAvatarPath("astronaut_face"))) {}
  RasterSyntheticRenderer renderer;
  SceneOptions scene;  // 640×480, focal 640
};

TEST_F(RasterAstronaut, DrawsTheFaceWhereTheGeometrySaysAtEveryPose) {
  ASSERT_TRUE(renderer.textured());
  for (const EulerDeg e : {EulerDeg{0, 0, 0}, EulerDeg{40, 0, 0}, EulerDeg{-30, 20, 10}}) {
    HeadPose pose = renderer.head().frontalPose(scene.camera);
    pose.rotation = HeadPose::fromEuler(e).rotation;
    const cv::Mat drawn = faceMask(renderer, nullptr, pose, scene);
    const cv::Mat truth = renderer.head().silhouette(nullptr, pose, scene.camera);
    EXPECT_GT(maskIoU(drawn, truth), 0.97) << "yaw " << e.yaw;
  }
}

TEST_F(RasterAstronaut, TheKeyLightShadesTheSideItComesFrom) {
  const HeadPose pose = renderer.head().frontalPose(scene.camera);
  const ImagePoints uv = renderer.projectVertices(nullptr, pose, scene.camera);
  // Patches on the two cheeks, below each outer eye corner.
  auto patchMean = [&](const cv::Mat& img, int v, int below = 25) {
    const cv::Point c(int(uv(v, 0)), int(uv(v, 1) + below));
    cv::Mat grey;
    cv::cvtColor(img(cv::Rect(c.x - 5, c.y - 5, 11, 11)), grey, cv::COLOR_BGR2GRAY);
    return cv::mean(grey)[0];
  };
  scene.lightAzimuthDeg = -60;  // from the camera's left = the subject's right = image left
  const cv::Mat fromLeft = renderer.render(nullptr, pose, scene);
  scene.lightAzimuthDeg = 60;
  const cv::Mat fromRight = renderer.render(nullptr, pose, scene);
  EXPECT_GT(patchMean(fromLeft, kEyeOuterR) - patchMean(fromRight, kEyeOuterR), 8);
  EXPECT_GT(patchMean(fromRight, kEyeOuterL) - patchMean(fromLeft, kEyeOuterL), 8);
  scene.lightGain = 0.3;
  const cv::Mat dim = renderer.render(nullptr, pose, scene);
  EXPECT_LT(patchMean(dim, kNoseTip, 0), patchMean(fromRight, kNoseTip, 0) - 10);
}

TEST_F(RasterAstronaut, FarSideVerticesAreHiddenWhenTheHeadTurns) {
  HeadPose pose = renderer.head().frontalPose(scene.camera);
  const std::vector<bool> frontal = renderer.visibleVertices(nullptr, pose, scene);
  EXPECT_TRUE(frontal[kNoseTip] && frontal[kEyeOuterR] && frontal[kEyeOuterL]);
  // Positive yaw turns the nose to the image's left: the subject's right side (image left)
  // turns away, the left comes round to face the camera.
  pose.rotation = HeadPose::fromEuler({70, 0, 0}).rotation;
  const std::vector<bool> turned = renderer.visibleVertices(nullptr, pose, scene);
  EXPECT_TRUE(turned[kNoseTip]);
  EXPECT_TRUE(turned[kEyeOuterL]);
  EXPECT_FALSE(turned[kEyeOuterR]);
  int hidden = 0;
  for (bool v : turned) hidden += !v;
  EXPECT_GT(hidden, 60) << "a 70° turn hides a good part of one side";
}

TEST_F(RasterAstronaut, ColourRendersAreDeterministicAndLeaveTheBackgroundAlone) {
  const HeadPose pose = renderer.head().frontalPose(scene.camera);
  scene.background = cv::Mat(480, 640, CV_8UC3, cv::Scalar(10, 200, 30));
  const cv::Mat a = renderer.render(nullptr, pose, scene), b = renderer.render(nullptr, pose, scene);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0);
  EXPECT_EQ(a.at<cv::Vec3b>(5, 5), cv::Vec3b(10, 200, 30));
}

TEST_F(RasterAstronaut, AHeadAcrossTheCameraPlaneIsDrawnWithoutFailing) {
  // Part of the head behind the camera and part just in front of it, where projections run
  // off to infinity: what is in front is clipped to the image, nothing overflows.
  for (const double z : {30.0, 1.0, -200.0}) {
    HeadPose pose = renderer.head().frontalPose(scene.camera);
    pose.translation.z() = z;
    const cv::Mat img = renderer.render(nullptr, pose, scene);
    EXPECT_EQ(img.size(), cv::Size(640, 480)) << z;
    EXPECT_EQ(renderer.visibleVertices(nullptr, pose, scene).size(), size_t(renderer.head().vertexCount()));
  }
}

}  // namespace
}  // namespace fc
