// Scripted scenes through the real renderer: seeds, occluder and the truth each frame carries.
#include "core/synth/feature_vertices.h"
#include "core/synth/scripted_scene.h"
#include "ui/render/vtk_synthetic_renderer.h"

#include "core/mesh/builtin_avatars.h"
#include "core/features/feature_points.h"
#include "core/mesh/load_avatar_mesh.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace fc {
namespace {

class ScriptedRender : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { renderer = new VtkSyntheticRenderer(loadAvatarMesh(builtinAvatarPath())); }
  static void TearDownTestSuite() { delete renderer; renderer = nullptr; }
  static VtkSyntheticRenderer* renderer;
};
VtkSyntheticRenderer* ScriptedRender::renderer = nullptr;

TEST_F(ScriptedRender, SameSeedGivesIdenticalFramesOtherSeedDiffers) {
  const MotionScript combined = MotionScript::builtin("combined");
  const ScriptedScene a(*renderer, combined, SceneOptions{}, 42);
  const ScriptedScene b(*renderer, combined, SceneOptions{}, 42);
  const ScriptedScene c(*renderer, combined, SceneOptions{}, 43);
  for (const int i : {0, 37, 120}) {
    const SynthFrame fa = a.frame(i), fb = b.frame(i), fc = c.frame(i);
    EXPECT_EQ(cv::norm(fa.image, fb.image, cv::NORM_INF), 0.0) << "frame " << i;
    EXPECT_GT(cv::norm(fa.image, fc.image, cv::NORM_L1) / fa.image.total(), 5.0) << "frame " << i;
  }
}

TEST_F(ScriptedRender, FirstFrameIsFrontalAtTheDefaultDistance) {
  const SceneOptions scene;
  const ScriptedScene s(*renderer, MotionScript::builtin("yaw"), scene, 1);
  const SynthFrame f = s.frame(0);
  EXPECT_LT(rotationErrorDeg(f.pose, HeadPose{}), 1e-9);
  EXPECT_NEAR(f.pose.translation.z(), renderer->head().defaultDistanceMm(scene.camera), 1e-9);
  // The face fills a sensible part of 640×480: its projected height is 45% of the frame.
  const ImagePoints uv = renderer->projectVertices(nullptr, f.pose, scene.camera);
  const double height = uv.col(1).maxCoeff() - uv.col(1).minCoeff();
  EXPECT_GT(height, 0.35 * 480);
  EXPECT_LT(height, 0.55 * 480);
}

TEST_F(ScriptedRender, OccluderHidesThirtyPercentOfTheFaceAtItsPeak) {
  const ScriptedScene s(*renderer, MotionScript::builtin("occluder"), SceneOptions{}, 3);
  double peak = 0;
  int occludedFrames = 0;
  for (int i = 0; i < s.frameCount(); i += 3) {
    const SynthFrame f = s.frame(i);
    peak = std::max(peak, f.occludedFraction);
    if (f.occluder.visible) ++occludedFrames;
    if (f.channels.occluder == 0) EXPECT_FALSE(f.occluder.visible) << "frame " << i;
  }
  EXPECT_NEAR(peak, 0.30, 0.01);
  EXPECT_GT(occludedFrames, 5);
  // The hand is really drawn: at the peak, pixels inside it differ from the unoccluded render.
  const SynthFrame f = s.frame(42);
  ASSERT_TRUE(f.occluder.visible);
  SceneOptions clear = s.baseScene();
  const cv::Mat unoccluded = renderer->render(nullptr, f.pose, clear);
  const cv::Mat hand = occluderMask(f.image.size(), f.occluder);
  cv::Mat diff;
  cv::absdiff(f.image, unoccluded, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::mean(diff, hand)[0], 10.0);
  cv::Mat outside;
  cv::bitwise_not(hand, outside);
  EXPECT_EQ(cv::mean(diff, outside)[0], 0.0);
}

TEST_F(ScriptedRender, LightingScriptChangesTheFaceBrightness) {
  const ScriptedScene s(*renderer, MotionScript::builtin("lighting"), SceneOptions{}, 5);
  const SynthFrame bright = s.frame(0), dim = s.frame(40);
  ASSERT_LT(dim.channels.light, bright.channels.light);
  const cv::Mat maskBright = renderer->head().silhouette(nullptr, bright.pose, s.baseScene().camera);
  const cv::Mat maskDim = renderer->head().silhouette(nullptr, dim.pose, s.baseScene().camera);
  cv::Mat grayB, grayD;
  cv::cvtColor(bright.image, grayB, cv::COLOR_BGR2GRAY);
  cv::cvtColor(dim.image, grayD, cv::COLOR_BGR2GRAY);
  EXPECT_LT(cv::mean(grayD, maskDim)[0], 0.85 * cv::mean(grayB, maskBright)[0]);
}

TEST_F(ScriptedRender, FramesCarryTheTrueFeaturePointsOnTheDrawnFace) {
  ScriptedScene s(*renderer, MotionScript::builtin("roll"), SceneOptions{}, 2);
  s.setFeatures(featureVertices(builtinAvatarPath().parent_path() / "landmarks.json", renderer->head().vertexCount()));
  ASSERT_EQ(s.features().size(), 16u);
  const SynthFrame f = s.frame(30);  // roll +30°
  ASSERT_EQ(f.features.rows(), 16);
  const ImagePoints all = renderer->projectVertices(nullptr, f.pose, s.baseScene().camera);
  const cv::Mat face = renderer->head().silhouette(nullptr, f.pose, s.baseScene().camera);
  for (size_t i = 0; i < s.features().size(); ++i) {
    EXPECT_EQ(f.features.row(Eigen::Index(i)), all.row(s.features()[i].vertex));
    EXPECT_EQ(face.at<uchar>(cvRound(f.features(Eigen::Index(i), 1)), cvRound(f.features(Eigen::Index(i), 0))), 255);
  }
  // Rolled +30° (about +z, forward): the subject's left eye corner (image right) moves down.
  EXPECT_GT(f.features(kLeftEyeOuter, 1), f.features(kRightEyeOuter, 1) + 30);
}

}  // namespace
}  // namespace fc
