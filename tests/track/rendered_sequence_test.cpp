// The trackers on sequences from the real ground-truth renderer (core/synth scripts drawn by
// ui/render's VTK renderer: shading, its own texture sampling and occluder). Runs under Xvfb
// (`xvfb-run -a ctest`). Short sequences at 320×240 so the suite stays fast; bounds are the
// measured figures with a margin (docs/head-pose.md).
#include "core/detect/blazeface_decoding.h"
#include "core/detect/face_detector.h"
#include "core/detect/feature_point_init.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/synth/scripted_scene.h"
#include "core/track/cylinder_head_tracker.h"
#include "core/track/feature_head_tracker.h"
#include "core/track/initial_cylinder.h"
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

  // The face the detector finds on a sequence's first frame (the start of every run).
  static FaceCandidate firstFace(const SynthFrame& f, DetectorKind kind, const PinholeCamera& cam) {
    const auto faces = makeFaceDetector(kind)->detect(f.image);
    EXPECT_FALSE(faces.empty()) << "the detector finds the rendered face";
    if (!faces.empty()) return faces[0];
    FaceCandidate c;
    c.box = cv::boundingRect(renderer->head().silhouette(nullptr, f.pose, cam));
    return c;
  }

  // fromFeaturePoints: the cylinder placed from the face's feature points (initFeaturePoints,
  // the landmark network), as the cloning pipeline and `facecloner track` start; otherwise
  // from the detector's face alone (the cascade's box share or BlazeFace's keypoints).
  static Run track(const std::string& motion, int frames, const std::string& method,
                   DetectorKind detector = DetectorKind::Cascade, bool fromFeaturePoints = false) {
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
        // As `facecloner track` starts: the detector's face through initialCylinder (the
        // cascade's box share, or BlazeFace's keypoints).
        const double faceWidthMm = kSilhouetteBoxCylinderShare * widthMm;
        const FaceCandidate face = firstFace(f, detector, base.camera);
        r = t->initialise(f.image, fromFeaturePoints ? initialCylinder(face, initFeaturePoints(f.image, face).points,
                                                                       base.camera, faceWidthMm)
                                                     : initialCylinder(face, base.camera, faceWidthMm));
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
  // Measured: mean yaw 0.92°, pitch 0.72°, rotation 1.52°, final 0.00° (before the 70° × 0.75
  // template oval and the 10° key frames: 1.54 / 0.61 / 1.88; 3.5° leaked into pitch while the
  // cylinder was as wide as the box).
  // With the registration's shading field (session 9) the astronaut reads 1.4–1.6° here: see
  // ChmStartedFromTheFeaturePointsFollowsYawAndPitch and docs/head-pose.md's session 9 note.
  const Run chm = track("yaw", 40, "chm");
  EXPECT_EQ(chm.stats.lostFrames, 0);
  EXPECT_LT(chm.stats.meanYaw, 2.0);
  EXPECT_LT(chm.stats.meanPitch, 1.2);
  EXPECT_LT(chm.stats.meanRotation, 2.2);
  EXPECT_LT(chm.stats.finalRotation, 1.0);
  const Run feat = track("yaw", 40, "features");
  EXPECT_LT(chm.stats.meanRotation, feat.stats.meanRotation);
}

TEST_F(RenderedSequence, ChmFollowsPitch) {
  // Measured: mean pitch 0.69°, rotation 0.92°, max 1.93° (before the 70° × 0.75 oval and the
  // 10° key frames: 1.92 / 2.12 / 3.24).
  const Run chm = track("pitch", 40, "chm");
  EXPECT_EQ(chm.stats.lostFrames, 0);
  EXPECT_LT(chm.stats.meanPitch, 1.5);
  EXPECT_LT(chm.stats.meanRotation, 1.8);
  EXPECT_LT(chm.stats.maxRotation, 3.5);
}

TEST_F(RenderedSequence, ChmFollowsRollClosely) {
  // Measured: mean roll 0.18°, rotation 1.05°, max 1.83° (before: 0.11 / 1.11 / 2.74).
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
  // Measured: max rotation error 2.59° over the whole sequence (1.65° before the 70° × 0.75
  // oval and the 10° key frames).
  EXPECT_LT(chm.rotationError[last + 5], 2.0);
  EXPECT_LT(chm.stats.maxRotation, 3.5);
}

TEST_F(RenderedSequence, BothDetectorsGiveTheSameStartingCylinder) {
  // The cascade's box and BlazeFace's differ (BlazeFace's, mapped to the cascade's
  // convention, is wider and higher on this face); the cylinders placed from the cascade's box
  // share and from BlazeFace's keypoints agree. Measured (320×240): boxes 98 vs 112.5 px wide
  // (+15 %), centres 1.6 px apart horizontally and 6 px vertically; spans 73.5 × 98 vs
  // 76.2 × 103.3 px (+3.7 %, +5.4 %), centres 0.4 and 1.2 px apart.
  SceneOptions base;
  base.camera = PinholeCamera::forImage(320, 240);
  const ScriptedScene scene(*renderer, MotionScript::builtin("yaw").resampled(30), base, 1);
  const SynthFrame f = scene.frame(0);
  const FaceCandidate cascade = firstFace(f, DetectorKind::Cascade, base.camera);
  const FaceCandidate blaze = firstFace(f, DetectorKind::BlazeFace, base.camera);
  ASSERT_EQ(blaze.keypoints.size(), size_t(kBfKeypointCount));
  const cv::Rect2d a = cylinderSpanFromFace(cascade), b = cylinderSpanFromFace(blaze);
  EXPECT_NEAR(b.width / a.width, 1.0, 0.06);
  EXPECT_NEAR(b.height / a.height, 1.0, 0.08);
  EXPECT_LT(std::abs((b.x + b.width / 2) - (a.x + a.width / 2)), 0.05 * a.width);
  EXPECT_LT(std::abs((b.y + b.height / 2) - (a.y + a.height / 2)), 0.05 * a.height);
}

TEST_F(RenderedSequence, ChmStartedFromTheFeaturePointsFollowsYawAndPitch) {
  // As the cloning pipeline starts: BlazeFace's face (its defaults: the letterbox first, no
  // re-framing), the landmark network's points, the cylinder from their eye and mouth corners.
  // Measured (320×240): yaw case mean yaw 0.83°, pitch 0.86°, final 0.00°; pitch case mean
  // pitch 1.27°, max rotation 3.05° (from BlazeFace's re-framed keypoints: 1.02 / 0.75 / 0.00
  // and 1.05 / 1.88; from its keypoints without re-framing the yaw case's mean yaw was 1.51°).
  // The max bound is the cascade start's (ChmFollowsPitch): at this size the eye distance is
  // 43 px and a pixel of start moves the pitch peak; at 640×480 the pitch case's max is 2.53°
  // against 2.45° from re-framed keypoints (docs/head-pose.md).
  // With the registration's shading field (shading_field.h, session 9) the astronaut's yaw case
  // reads 1.81° here (0.83° before). This test tracks with the bare cylinder (no face relief,
  // no landmark check), and it is the bare cylinder that the field costs: its normals are not
  // the face's, and the field fits them to the shape error. Through `facecloner track` (320×240,
  // the same motion, session 10): bare cylinder (--no-face-relief) yaw 0.66 → 1.88° with the
  // field; with the relief, the product's default, 1.73 → 1.18° (40 frames) and 1.87 → 1.29°
  // (120 frames) — there the field helps this face too (docs/population.md, "The shading field").
  const Run yaw = track("yaw", 40, "chm", DetectorKind::BlazeFace, true);
  EXPECT_EQ(yaw.stats.lostFrames, 0);
  EXPECT_LT(yaw.stats.meanYaw, 2.2);
  EXPECT_LT(yaw.stats.meanPitch, 1.2);
  EXPECT_LT(yaw.stats.finalRotation, 1.0);
  const Run pitch = track("pitch", 40, "chm", DetectorKind::BlazeFace, true);
  EXPECT_EQ(pitch.stats.lostFrames, 0);
  EXPECT_LT(pitch.stats.meanPitch, 1.5);
  EXPECT_LT(pitch.stats.maxRotation, 3.5);
  std::cout << "from the feature points: yaw case mean yaw " << yaw.stats.meanYaw << ", pitch " << yaw.stats.meanPitch
            << ", final " << yaw.stats.finalRotation << "; pitch case mean pitch " << pitch.stats.meanPitch
            << ", max rotation " << pitch.stats.maxRotation << "\n";
}

}  // namespace
}  // namespace fc
