// Issue 16, the recovery under a hand, on the scene it was found on (a TRAINING face: this
// guards the rule, it does not measure the population). Rendered by VTK, as `facecloner
// evaluate-pose --split train --faces bald_a_1 --renderers vtk --sizes 640x480 --motions
// lighting,occluder,occluder70` renders it: 6th training face, light elevation 25°, azimuth
// −50°, seed 1 + 7·5 + 2. Needs an X display (CI runs `xvfb-run -a ctest`).
#include "core/clone/rendered_pose_evaluation.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/synth/face_population.h"
#include "core/synth/population_scene.h"
#include "ui/render/vtk_synthetic_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

namespace fc {
namespace {

// While the hand hides 75 % of bald_a_1's face, the landmark pose measured under it seeds a
// recovery 62° off; the last good template, sampled while the hand slid in, matches there at
// 0.86 and the check (the same measurement) agrees, so without a key frame's say 27 frames
// are reported tracked ≈ 60° wrong (measured). The recovery rule alone stops it: a recovery far
// from the last good pose that only that template vouches for is refused
// (ChmOptions::recoverFromTemplateMaxJumpDeg); the defaults add ChmOptions::unrecognisedBelow.
TEST(PopulationRecovery, ARecoveryUnderTheHandNeedsTheKeyFrameNotTheTemplateThatHoldsTheHand) {
  const auto dir = defaultPopulationDir();
  ASSERT_FALSE(dir.empty());
  const std::vector<PopulationFace> train = populationSplit(readPopulation(dir), "train");
  const auto at = std::find_if(train.begin(), train.end(), [](const PopulationFace& f) { return f.id == "bald_a_1"; });
  ASSERT_NE(at, train.end());
  const size_t si = size_t(at - train.begin());
  ASSERT_EQ(si, 5u) << "the scene below is the 6th training face's";
  const AvatarMesh mesh = loadAvatarMesh(at->mesh);
  VtkSyntheticRenderer renderer(mesh);
  // Its place in the evaluation's list `lighting,occluder,occluder70` is 2.
  const PopulationScene room =
      populationScene(MotionScript::builtin("occluder70"), si, 2, PinholeCamera::forImage(640, 480));
  ASSERT_EQ(room.scene.lightElevationDeg, 25);
  const ScriptedScene scripted(renderer, room.script, room.scene, room.seed);

  PoseRunOptions o;
  o.sensorNoiseGrey = 2;
  const PoseRunResult defaults = runRenderedPoseCase(scripted, o);
  o.unrecognisedBelow = 0;
  const PoseRunResult recoveryRuleOnly = runRenderedPoseCase(scripted, o);
  o.recoverFromTemplateMaxJumpDeg = 0;
  const PoseRunResult trusting = runRenderedPoseCase(scripted, o);
  std::cout << "bald_a_1 occluder70 (VTK): tracked > 10° with the defaults " << defaults.silentFailures
            << ", with the recovery rule only " << recoveryRuleOnly.silentFailures << ", trusting the template "
            << trusting.silentFailures << " (max " << trusting.stats.maxRotation << "°)\n";
  EXPECT_GE(trusting.silentFailures, 10) << "the scene no longer shows a recovery onto the hand";
  for (const PoseRunResult* r : {&defaults, &recoveryRuleOnly}) {
    EXPECT_EQ(r->silentFailures, 0);
    // Measured 33 / 34: one frame at the edge of 70 % hidden is tracked, within 10° (above).
    EXPECT_GE(r->heavyOccludedLost, r->heavyOccludedFrames - 1);
    EXPECT_GE(r->framesToRecover, 0);
    EXPECT_LE(r->framesToRecover, 5);
  }
}

}  // namespace
}  // namespace fc
