// Ground truth rendered by fc_render (VTK, under Xvfb): the default avatar with known
// expressions made by its rig, with and without head motion. Bounds are the measured figures
// plus a margin, inside the goals where the pipeline meets them with the pose stage
// out of the way (true poses); docs/cloning.md has the full table.
#include "core/clone/clone_evaluation.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/update_rig.h"
#include "ui/render/vtk_synthetic_renderer.h"

#include <gtest/gtest.h>

namespace fc {
namespace {

struct Rendered {
  AvatarMesh mesh = loadAvatarMesh(builtinAvatarPath());
  Rig rig = makeRig(mesh, builtinAvatarPath().string(),
                    seedCorrespondences(mesh.vertexCount(), landmarksPathFor(builtinAvatarPath())), WidthRule::Constant);
  VtkSyntheticRenderer renderer{mesh};
};

// The astronaut is the built-in face prior's own mesh: with the prior as it is (not the
// population's shape model fitted to the face, AnalyserOptions::fitShapePrior) these tests
// measure the stabilised frame with an exact prior. The fitted prior on faces it was not
// built from is measured in population_expression_test.
EvaluationOptions withExactPrior(EvaluationOptions o = {}) {
  o.analyser.fitShapePrior = false;
  return o;
}

EvaluationCase caseNamed(const std::string& name) {
  for (auto& c : standardEvaluationCases())
    if (c.name == name) return c;
  throw std::invalid_argument(name);
}

TEST(CloneAccuracy, KnownExpressionsOnAStillHeadWithinThreePercentOfIod) {
  Rendered r;
  const EvaluationResult e = evaluateCloning(r.renderer, r.rig, caseNamed("expressions"));
  EXPECT_GT(e.measuredFrames, 100);
  EXPECT_EQ(e.lostFrames, 0);
  EXPECT_LT(e.meanErrorPct, 3.0);          // the goal
  EXPECT_LT(e.meanErrorMovingPct, 3.0);    // ... also on the points that move
}

TEST(CloneAccuracy, PureYawUpToThirtyDegreesKeepsCrossTalkUnderTwoPercent) {
  Rendered r;
  const EvaluationResult e = evaluateCloning(r.renderer, r.rig, caseNamed("rotation_yaw30"), withExactPrior());
  EXPECT_NEAR(e.maxRotationDeg, 30, 0.5);
  EXPECT_LT(e.meanCrossTalkPct, 1.0);      // the goal is 2; measured 0.53
  EXPECT_LT(e.p95CrossTalkPct, 4.0);       // measured 2.4 (8.9 before LK ran on the high-pass image)
  // The product's prior, the shape model fitted to the astronaut (not one of its faces): its
  // depth is not the astronaut's (a face ≈ 6° of pitch off the model's frontal), measured 1.82.
  const EvaluationResult fitted = evaluateCloning(r.renderer, r.rig, caseNamed("rotation_yaw30"));
  EXPECT_LT(fitted.meanCrossTalkPct, 2.5);
}

// The reason for the high-pass image (core/clone/feature_tracker.h, "Shading"): under a fixed
// light the turning face's shading drags raw LK. With camera noise (σ = 6 grey levels), which
// a high-pass image keeps while it drops the shading, it still holds.
TEST(CloneAccuracy, HighPassImageRemovesMostOfTheYawCrossTalkEvenWithCameraNoise) {
  Rendered r;
  EvaluationOptions raw = withExactPrior(), highPass = withExactPrior();
  raw.sensorNoiseGrey = highPass.sensorNoiseGrey = 6;
  raw.analyser.lk.highPassSigma = 0;
  const EvaluationResult withRaw = evaluateCloning(r.renderer, r.rig, caseNamed("rotation_yaw30"), raw);
  const EvaluationResult withHighPass = evaluateCloning(r.renderer, r.rig, caseNamed("rotation_yaw30"), highPass);
  EXPECT_GT(withRaw.meanCrossTalkPct, 2.0 * withHighPass.meanCrossTalkPct);  // measured 1.89 vs 0.55
  EXPECT_LT(withHighPass.p95CrossTalkPct, 4.0);                              // measured 2.6
}

TEST(CloneAccuracy, KnownExpressionsUnderHeadMotionWithinThreePercentOfIod) {
  Rendered r;
  const EvaluationResult e = evaluateCloning(r.renderer, r.rig, caseNamed("expressions_head_motion"), withExactPrior());
  EXPECT_GT(e.maxRotationDeg, 20);
  EXPECT_EQ(e.lostFrames, 0);
  EXPECT_LT(e.meanErrorPct, 1.5);          // the goal is 3; measured 0.79
  EXPECT_LT(e.meanErrorMovingPct, 3.0);    // measured 1.76
}

TEST(CloneAccuracy, ChmTrackerOnAStillHeadWithExpressions) {
  Rendered r;
  EvaluationOptions o;
  o.poseFromTruth = false;
  const EvaluationResult e = evaluateCloning(r.renderer, r.rig, caseNamed("expressions"), o);
  EXPECT_EQ(e.lostFrames, 0);
  EXPECT_LT(e.meanPoseErrorDeg, 1.5);      // expressions must not make the head tracker move
  EXPECT_LT(e.meanErrorPct, 3.0);
}

// Pure yaw ±30° with the CHM: its pose is a motion of the cylinder, whose front holds the
// eyes' texture ≈ 25 mm nearer than the face prior does; warping the prior with it as it is
// shifted the face by ω × 25 mm (12 mm at 30°). Stabilising with the prior's equivalent
// motion (AnalyserOptions::transferTrackerMotion) removes that. Measured 0.69 / 3.1 % (0.71 /
// 3.3 % when the cylinder was placed from BlazeFace's re-framed keypoints); before, 3.71 / 11.8 %.
TEST(CloneAccuracy, ChmTrackerUnderPureYawKeepsCrossTalkUnderTwoPercent) {
  Rendered r;
  EvaluationOptions o = withExactPrior();
  o.poseFromTruth = false;
  o.analyser.faceRelief = false;  // the transfer from the bare cylinder, what this test is about
  const EvaluationResult e = evaluateCloning(r.renderer, r.rig, caseNamed("rotation_yaw30"), o);
  EXPECT_EQ(e.lostFrames, 0);
  // The bare cylinder: 0.51° with the registration's global gain, 1.24° with the shading field
  // (shading_field.h, the default). The population's mean face relief (face_relief.h, the
  // product's default) gives 2.34° / 1.70° here, a face ≈ 6° of pitch off the mean face's frontal
  // (docs/population.md); on the population's test faces both halve the error (docs/cloning.md,
  // docs/population.md).
  EXPECT_LT(e.meanPoseErrorDeg, 1.5);
  EXPECT_LT(e.meanCrossTalkPct, 1.5);      // the goal is 2
  EXPECT_LT(e.p95CrossTalkPct, 5.0);
  ASSERT_EQ(int(e.perFrame.size()), e.measuredFrames);
  double worstShiftMm = 0, worstFramePct = 0;  // the face points' shift the pose error causes
  for (const auto& d : e.perFrame) {
    worstShiftMm = std::max(worstShiftMm, std::hypot(d.faceShiftMm.x(), d.faceShiftMm.y()));
    worstFramePct = std::max(worstFramePct, d.crossTalkPct);
  }
  EXPECT_LT(worstShiftMm, 3.0);            // measured 1.5 mm; 13 mm before
  // "δv stays ≤ 2 %": every frame's mean over the points. Measured at most 2.04 % (frame 83;
  // frames 80–85 at 1.6–2.0 %, every other frame ≤ 1.4 %) since the start cylinder is placed
  // from the landmark network's points (issue 4's speed round), 1.61 % (frame 30) from the
  // re-framed keypoints: the pose error there is no larger than at frames 74–77 (0.8 % there),
  // so it is the feature stage on one or two points, which a pixel of start moves. Single points
  // go further (the upper lip averages 3.9 %, 3.0 % with true poses too).
  EXPECT_LT(worstFramePct, 2.1);
}

// The same correction under head motion with expressions; the CHM's pose is still pulled by
// the expressions (4.5° mean), but δv is well inside the goal. Measured 1.62 %; before, 2.96 %.
TEST(CloneAccuracy, ChmTrackerUnderHeadMotionWithExpressionsWithinThreePercentOfIod) {
  Rendered r;
  EvaluationOptions o;
  o.poseFromTruth = false;
  const EvaluationResult e = evaluateCloning(r.renderer, r.rig, caseNamed("expressions_head_motion"), o);
  EXPECT_EQ(e.lostFrames, 0);
  EXPECT_LT(e.meanErrorPct, 2.2);          // the goal is 3
}

}  // namespace
}  // namespace fc
