// Issue 16, the recovery under a hand, on the scenes it was found on: a TRAINING face (guards
// that rule, it does not measure the population) and a test face (the recovery's
// re-registration, found on it as the one frame the test population still had wrong). Rendered by VTK, as `facecloner
// evaluate-pose --split train --faces bald_a_1 --renderers vtk --sizes 640x480 --motions
// lighting,occluder,occluder70` renders it: 6th training face, light elevation 25°, azimuth
// −50°, seed 1 + 7·5 + 2. Needs an X display (CI runs `xvfb-run -a ctest`).
#include "core/clone/rendered_pose_evaluation.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/synth/face_population.h"
#include "core/synth/motion_script.h"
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

// Test face voc001009_woman (1st of the test split), occluder70 in the full motion list (its
// 12th), as `facecloner evaluate-pose --split test --faces voc001009_woman --renderers vtk
// --sizes 640x480` renders it. As the hand leaves (26 % still hidden) the recovery matches at
// 0.94 at a yaw 10° off (measured 10.1°): its registration started from a seed and stopped
// short. Re-registered against the nearest key frame, as every tracked frame is
// (ChmOptions::reregisterRecovery) until it stops turning, that frame is 0.4° off (measured; one
// pass: 0.6°).
TEST(PopulationRecovery, ARecoveredPoseIsReregisteredAgainstItsKeyFrameOnATestFace) {
  const auto dir = defaultPopulationDir();
  ASSERT_FALSE(dir.empty());
  const std::vector<PopulationFace> test = populationSplit(readPopulation(dir), "test");
  ASSERT_FALSE(test.empty());
  ASSERT_EQ(test.front().id, "voc001009_woman");
  const auto& names = MotionScript::builtinNames();
  const size_t mi = size_t(std::find(names.begin(), names.end(), "occluder70") - names.begin());
  ASSERT_EQ(mi, 11u) << "the scene below is occluder70's place in the full list";
  const AvatarMesh mesh = loadAvatarMesh(test.front().mesh);
  VtkSyntheticRenderer renderer(mesh);
  const PopulationScene room = populationScene(MotionScript::builtin("occluder70"), 0, mi, PinholeCamera::forImage(640, 480));
  const ScriptedScene scripted(renderer, room.script, room.scene, room.seed);

  PoseRunOptions o;
  o.sensorNoiseGrey = 2;
  const PoseRunResult defaults = runRenderedPoseCase(scripted, o);
  o.reregisterRecovery = false;
  const PoseRunResult asFound = runRenderedPoseCase(scripted, o);
  auto worstRecovery = [](const PoseRunResult& r) {
    double worst = 0;
    for (size_t f = 0; f < r.status.size(); ++f)
      if (r.status[f] == "recovered") worst = std::max(worst, r.rotationError[f]);
    return worst;
  };
  std::cout << "voc001009_woman occluder70 (VTK): worst recovered frame " << worstRecovery(defaults) << "° re-registered, "
            << worstRecovery(asFound) << "° as found; tracked > 10°: " << defaults.silentFailures << " / "
            << asFound.silentFailures << "\n";
  EXPECT_GE(worstRecovery(asFound), 5) << "the scene no longer shows a recovery that stops short";
  EXPECT_LT(worstRecovery(defaults), 2);
  EXPECT_EQ(defaults.silentFailures, 0);
  EXPECT_GE(defaults.heavyOccludedLost, defaults.heavyOccludedFrames - 1);
  EXPECT_GE(defaults.framesToRecover, 0);
  EXPECT_LE(defaults.framesToRecover, 5);
}

}  // namespace
}  // namespace fc
