// The VTK renderer against the core geometry: what projectVertices says must be where the
// face is drawn. The face's pixels are found without any renderer internals: render the same
// pose over a black and over a white background; pixels that agree are the face's.
#include "ui/render/vtk_synthetic_renderer.h"

#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"

#include "tests/support/face_mask.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace fc {
namespace {

using test::faceMask;
using test::maskIoU;

constexpr int kNoseTip = 1;  // MediaPipe landmark index (landmarks.json "nose_tip")

cv::Rect2d pointsBox(const ImagePoints& uv) {
  const Eigen::Vector2d lo = uv.colwise().minCoeff(), hi = uv.colwise().maxCoeff();
  return {lo.x(), lo.y(), hi.x() - lo.x(), hi.y() - lo.y()};
}

// Pixel-centre box of a mask's set pixels, comparable with the projected points' box.
cv::Rect2d maskBox(const cv::Mat& mask) {
  const cv::Rect b = cv::boundingRect(mask);
  return {double(b.x), double(b.y), double(b.width - 1), double(b.height - 1)};
}

void expectBoxesAgree(const cv::Rect2d& a, const cv::Rect2d& b, double tolPx) {
  EXPECT_NEAR(a.x, b.x, tolPx);
  EXPECT_NEAR(a.y, b.y, tolPx);
  EXPECT_NEAR(a.x + a.width, b.x + b.width, tolPx);
  EXPECT_NEAR(a.y + a.height, b.y + b.height, tolPx);
}


class AstronautRender : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { renderer = new VtkSyntheticRenderer(loadAvatarMesh(builtinAvatarPath("astronaut_face"))); }
  static void TearDownTestSuite() { delete renderer; renderer = nullptr; }
  static VtkSyntheticRenderer* renderer;
  SceneOptions scene;
};
VtkSyntheticRenderer* AstronautRender::renderer = nullptr;

TEST_F(AstronautRender, IsTexturedAndCameraSized) {
  EXPECT_TRUE(renderer->textured());
  const cv::Mat img = renderer->render(nullptr, renderer->head().frontalPose(scene.camera), scene);
  EXPECT_EQ(img.cols, 640);
  EXPECT_EQ(img.rows, 480);
  EXPECT_EQ(img.type(), CV_8UC3);
}

TEST_F(AstronautRender, NoseTipProjectsOntoTheFace) {
  for (const double yaw : {0.0, 30.0, -30.0}) {
    HeadPose pose = renderer->head().frontalPose(scene.camera);
    pose.rotation = HeadPose::fromEuler({yaw, 10, 0}).rotation;
    const cv::Mat mask = faceMask(*renderer, nullptr, pose, scene);
    const ImagePoints uv = renderer->projectVertices(nullptr, pose, scene.camera);
    const cv::Point nose(cvRound(uv(kNoseTip, 0)), cvRound(uv(kNoseTip, 1)));
    ASSERT_TRUE(cv::Rect(0, 0, 640, 480).contains(nose));
    EXPECT_EQ(mask.at<uchar>(nose), 255) << "yaw " << yaw;
    EXPECT_EQ(mask.at<uchar>(5, 5), 0) << "the image corner is background";
  }
}

TEST_F(AstronautRender, SilhouetteBoxMatchesProjectedVertexBox) {
  for (const EulerDeg e : {EulerDeg{0, 0, 0}, EulerDeg{40, 0, 0}, EulerDeg{0, 25, 0}, EulerDeg{-20, -15, 25}}) {
    HeadPose pose = HeadPose::fromEuler(e, Eigen::Vector3d(30, -20, 500));
    const cv::Mat mask = faceMask(*renderer, nullptr, pose, scene);
    expectBoxesAgree(maskBox(mask), pointsBox(renderer->projectVertices(nullptr, pose, scene.camera)), 1.5);
  }
}

TEST_F(AstronautRender, OffCentrePrincipalPointIsHonoured) {
  scene.camera = PinholeCamera::forImage(640, 480, 700);
  scene.camera.cx = 290;
  scene.camera.cy = 265;
  const HeadPose pose = HeadPose::fromEuler({15, 5, 0}, Eigen::Vector3d(-10, 10, 550));
  const cv::Mat mask = faceMask(*renderer, nullptr, pose, scene);
  expectBoxesAgree(maskBox(mask), pointsBox(renderer->projectVertices(nullptr, pose, scene.camera)), 1.5);
}

TEST_F(AstronautRender, RenderedFaceMatchesTheCoreSilhouette) {
  const HeadPose pose = HeadPose::fromEuler({25, -10, 10}, Eigen::Vector3d(0, 0, 480));
  const cv::Mat rendered = faceMask(*renderer, nullptr, pose, scene);
  const cv::Mat core = renderer->head().silhouette(nullptr, pose, scene.camera);
  EXPECT_GT(maskIoU(rendered, core), 0.98);
}

TEST_F(AstronautRender, DeformedVerticesAreDrawn) {
  // Drop the chin and lower lip by 15 mm (mesh +Y is up): the drawn face grows downward by
  // exactly what the projection predicts.
  const HeadPose pose = renderer->head().frontalPose(scene.camera);
  Positions open = renderer->head().restVertices();
  const double mouthY = open(0, 1);  // upper lip, landmark 0
  for (Eigen::Index i = 0; i < open.rows(); ++i)
    if (open(i, 1) < mouthY - 3) open(i, 1) -= 15.0;
  const cv::Rect2d rest = maskBox(faceMask(*renderer, nullptr, pose, scene));
  const cv::Mat mask = faceMask(*renderer, &open, pose, scene);
  const cv::Rect2d deformed = maskBox(mask);
  expectBoxesAgree(deformed, pointsBox(renderer->projectVertices(&open, pose, scene.camera)), 1.5);
  EXPECT_GT(deformed.y + deformed.height, rest.y + rest.height + 10);
}

TEST_F(AstronautRender, LightGainDarkensTheFace) {
  const HeadPose pose = renderer->head().frontalPose(scene.camera);
  const cv::Mat mask = faceMask(*renderer, nullptr, pose, scene);
  scene.lightGain = 1.0;
  const double bright = cv::mean(renderer->render(nullptr, pose, scene), mask)[1];
  scene.lightGain = 0.4;
  const double dim = cv::mean(renderer->render(nullptr, pose, scene), mask)[1];
  EXPECT_LT(dim, 0.85 * bright);
}

TEST_F(AstronautRender, RenderingIsRepeatable) {
  const HeadPose pose = HeadPose::fromEuler({12, 3, -4}, Eigen::Vector3d(5, 0, 470));
  const cv::Mat a = renderer->render(nullptr, pose, scene);
  renderer->render(nullptr, HeadPose::fromEuler({-30, 0, 0}, Eigen::Vector3d(0, 0, 600)), scene);
  const cv::Mat b = renderer->render(nullptr, pose, scene);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

TEST_F(AstronautRender, SelfOcclusionHidesTheFarSideWhenTurned) {
  HeadPose front = renderer->head().frontalPose(scene.camera);
  const std::vector<bool> frontal = renderer->visibleVertices(nullptr, front, scene);
  ASSERT_EQ(frontal.size(), 468u);
  EXPECT_TRUE(frontal[kNoseTip]);
  const double frontalShare = double(std::count(frontal.begin(), frontal.end(), true)) / frontal.size();
  EXPECT_GT(frontalShare, 0.9) << "a face mask seen from the front shows nearly every vertex";

  HeadPose turned = front;
  turned.rotation = HeadPose::fromEuler({60, 0, 0}).rotation;  // nose toward image left
  const std::vector<bool> seen = renderer->visibleVertices(nullptr, turned, scene);
  const Positions h = renderer->head().headVertices(nullptr);
  int hidden = 0, hiddenOnFarSide = 0;
  for (size_t i = 0; i < seen.size(); ++i) {
    if (seen[i]) continue;
    ++hidden;
    if (h(Eigen::Index(i), 0) < 0) ++hiddenOnFarSide;  // head −x: the subject's right, turned away
  }
  EXPECT_GT(hidden, 20);
  EXPECT_GT(hiddenOnFarSide, 0.8 * hidden);
  // Every visible vertex lands on the drawn face.
  const cv::Mat mask = faceMask(*renderer, nullptr, turned, scene);
  const ImagePoints uv = renderer->projectVertices(nullptr, turned, scene.camera);
  for (size_t i = 0; i < seen.size(); ++i)
    if (seen[i]) {
      const cv::Point p(cvRound(uv(Eigen::Index(i), 0)), cvRound(uv(Eigen::Index(i), 1)));
      EXPECT_GT(cv::countNonZero(mask(cv::Rect(p.x - 1, p.y - 1, 3, 3))), 0) << "vertex " << i;
    }
}

TEST(SuzanneRender, UntexturedSuzanneIsDrawnWhereProjected) {
  VtkSyntheticRenderer r(loadAvatarMesh(builtinAvatarPath("suzanne")));
  EXPECT_FALSE(r.textured());
  EXPECT_NEAR(r.head().extentMm().x(), kDefaultHeadWidthMm, 1e-9);
  SceneOptions scene;
  const HeadPose pose = HeadPose::fromEuler({20, 10, 0}, Eigen::Vector3d(0, 0, r.head().defaultDistanceMm(scene.camera)));
  const cv::Mat mask = faceMask(r, nullptr, pose, scene);
  expectBoxesAgree(maskBox(mask), pointsBox(r.projectVertices(nullptr, pose, scene.camera)), 1.5);
  const cv::Mat img = r.render(nullptr, pose, scene);
  const cv::Scalar mean = cv::mean(img, mask);
  EXPECT_GT(mean[2], mean[0]) << "Suzanne is drawn in the (warm) untextured colour";
}

}  // namespace
}  // namespace fc
