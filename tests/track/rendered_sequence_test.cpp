// The trackers on sequences from the real ground-truth renderer (core/synth scripts drawn by
// ui/render's VTK renderer: shading, its own texture sampling and occluder). Runs under Xvfb
// (`xvfb-run -a ctest`). Short sequences at 320×240 so the suite stays fast; bounds are the
// measured figures with a margin (docs/head-pose.md).
#include "core/detect/face_detector.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/synth/scripted_scene.h"
#include "core/track/cylinder_head_tracker.h"
#include "core/track/feature_head_tracker.h"
#include "core/track/pose_accuracy.h"
#include "ui/render/vtk_synthetic_renderer.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace fc {
namespace {

class RenderedSequence : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { renderer = new VtkSyntheticRenderer(loadAvatarMesh(builtinAvatarPath())); }
  static void TearDownTestSuite() {
    delete renderer;
    renderer = nullptr;
  }
  static VtkSyntheticRenderer* renderer;

  struct Run {
    PoseErrorStats stats;
    std::vector<double> rotationError;
    std::vector<double> occluded;  // true occluded fraction per frame
  };

  static Run track(const std::string& motion, int frames, const std::string& method) {
    SceneOptions base;
    base.camera = PinholeCamera::forImage(320, 240);
    const ScriptedScene scene(*renderer, MotionScript::builtin(motion).resampled(frames), base, 1);
    const double widthMm = renderer->head().extentMm().x();
    std::unique_ptr<HeadTracker> t;
    if (method == "chm") {
      // The box is the face detector's (below), as in `facecloner track`: the default share.
      ChmOptions o;
      o.faceWidthMm = kSilhouetteBoxCylinderShare * widthMm;
      t = std::make_unique<CylinderHeadTracker>(base.camera, o);
    } else {
      FeatureOptions o;
      o.faceWidthMm = kSilhouetteBoxCylinderShare * widthMm;
      t = std::make_unique<FeatureHeadTracker>(base.camera, o);
    }
    PoseErrorAccumulator acc;
    Run run;
    for (int k = 0; k < scene.frameCount(); ++k) {
      const SynthFrame f = scene.frame(k);
      TrackResult r;
      if (k == 0) {
        // The cascade, as `facecloner track` starts (the cylinder share is measured on its box).
        const auto faces = makeFaceDetector(DetectorKind::Cascade)->detect(f.image);
        EXPECT_FALSE(faces.empty()) << "the detector finds the rendered face";
        const cv::Rect box = faces.empty() ? cv::boundingRect(renderer->head().silhouette(nullptr, f.pose, base.camera))
                                           : cv::Rect(faces[0].box);
        r = t->initialise(f.image, box);
      } else {
        r = t->track(f.image);
      }
      acc.add(f.pose, r);
      run.rotationError.push_back(acc.lastRotationError());
      run.occluded.push_back(f.occludedFraction);
    }
    run.stats = acc.stats();
    return run;
  }
};
VtkSyntheticRenderer* RenderedSequence::renderer = nullptr;

TEST_F(RenderedSequence, ChmFollowsYawAndIsSteadierThanTheFeatureBaseline) {
  // Measured: mean yaw 1.54°, pitch 0.61° (3.5° leaked into pitch while the cylinder was as
  // wide as the box), rotation 1.88°, final 0.00°.
  const Run chm = track("yaw", 40, "chm");
  EXPECT_EQ(chm.stats.lostFrames, 0);
  EXPECT_LT(chm.stats.meanYaw, 2.5);
  EXPECT_LT(chm.stats.meanPitch, 1.5);
  EXPECT_LT(chm.stats.meanRotation, 3.0);
  EXPECT_LT(chm.stats.finalRotation, 1.0);
  const Run feat = track("yaw", 40, "features");
  EXPECT_LT(chm.stats.meanRotation, feat.stats.meanRotation);
}

TEST_F(RenderedSequence, ChmFollowsPitch) {
  // Measured: mean pitch 1.92°, rotation 2.12°, max 3.24°.
  const Run chm = track("pitch", 40, "chm");
  EXPECT_EQ(chm.stats.lostFrames, 0);
  EXPECT_LT(chm.stats.meanPitch, 3.0);
  EXPECT_LT(chm.stats.meanRotation, 3.5);
  EXPECT_LT(chm.stats.maxRotation, 5.0);
}

TEST_F(RenderedSequence, ChmFollowsRollClosely) {
  // Measured: mean roll 0.11°, rotation 1.11°, max 2.74°.
  const Run chm = track("roll", 30, "chm");
  EXPECT_EQ(chm.stats.lostFrames, 0);
  EXPECT_LT(chm.stats.meanRoll, 0.5);
  EXPECT_LT(chm.stats.meanRotation, 2.0);
  EXPECT_LT(chm.stats.maxRotation, 4.0);
}

TEST_F(RenderedSequence, ChmRecoversWithinFiveFramesAfterTheOccluder) {
  const Run chm = track("occluder", 60, "chm");
  EXPECT_EQ(chm.stats.lostFrames, 0);
  int last = -1;
  for (int k = 0; k < int(chm.occluded.size()); ++k)
    if (chm.occluded[k] > 0.01) last = k;
  ASSERT_GT(last, 0) << "the script has an occluder";
  ASSERT_LT(last + 5, int(chm.occluded.size()));
  // Measured: max rotation error 1.65° over the whole sequence.
  EXPECT_LT(chm.rotationError[last + 5], 2.0);
  EXPECT_LT(chm.stats.maxRotation, 3.5);
}

}  // namespace
}  // namespace fc
