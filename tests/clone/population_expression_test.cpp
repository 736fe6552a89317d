// Issue 17 on a face the tracking's parameters were NOT chosen on: a test face of the
// population (split = test in population.csv), rendered with the expression field and a dark
// mouth cavity, still head, the CHM's pose as in the product. The LK window and the landmark
// fusion, the shape model, the face relief and the eyelid profile were chosen on the training
// faces (docs/cloning.md, "Issue 17"); this asserts what they give here against the previous
// tracking on the same frames.
#include "core/clone/clone_evaluation.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/update_rig.h"
#include "core/synth/face_population.h"
#include "core/synth/mouth_cavity.h"
#include "ui/render/vtk_synthetic_renderer.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <stdexcept>
#include <string>

namespace fc {
namespace {

std::map<std::string, double> gains(const EvaluationResult& e) {
  std::map<std::string, double> g(e.gainPerExpression.begin(), e.gainPerExpression.end());
  g["all"] = e.gain;
  return g;
}

struct TestFace {
  AvatarMesh mesh;
  Rig rig;
  std::unique_ptr<VtkSyntheticRenderer> renderer;
};

TestFace testFace(const std::string& id) {
  const auto dir = defaultPopulationDir();
  if (dir.empty()) return {};
  const auto test = populationSplit(readPopulation(dir), "test");
  const auto face = std::find_if(test.begin(), test.end(), [&](const PopulationFace& f) { return f.id == id; });
  if (face == test.end()) throw std::runtime_error(id + " is no longer a test face");
  TestFace t;
  t.mesh = loadAvatarMesh(face->mesh);
  t.rig = makeRig(t.mesh, face->mesh.string(), seedCorrespondences(t.mesh.vertexCount(), landmarksPathFor(face->mesh)),
                  WidthRule::Constant);
  t.renderer = std::make_unique<VtkSyntheticRenderer>(MouthCavity().addTo(t.mesh));
  return t;
}

EvaluationCase fieldCase(const std::string& name) {
  for (const auto& c : fieldEvaluationCases())
    if (c.name == name) return c;
  throw std::invalid_argument(name);
}

// The product's defaults, and the tracking before issue 17's rounds: LK window 15 alone, the
// built-in face as the prior as it is, the bare cylinder's pose.
EvaluationOptions now() {
  EvaluationOptions o;
  o.poseFromTruth = false;
  return o;
}
EvaluationOptions former() {
  EvaluationOptions o = now();
  o.analyser.lk.window = 15;
  o.analyser.fusion.enabled = false;
  o.analyser.fitShapePrior = false;
  o.analyser.faceRelief = false;
  o.analyser.eyelids.enabled = false;
  return o;
}
// The defaults with the eyelids left to LK (before eyelid_profile.h).
EvaluationOptions lidsByLk() {
  EvaluationOptions o = now();
  o.analyser.eyelids.enabled = false;
  return o;
}

TEST(PopulationExpressions, TestFaceReadsExpressionsLargerThanTheFormerTracking) {
  TestFace t = testFace("voc001009_woman");
  if (!t.renderer) GTEST_SKIP() << "no tests/data/population in the source tree";
  const EvaluationResult a = evaluateCloning(*t.renderer, t.rig, fieldCase("field_expressions"), now());
  const EvaluationResult b = evaluateCloning(*t.renderer, t.rig, fieldCase("field_expressions"), former());
  auto ga = gains(a), gb = gains(b);
  // Measured (CHM): now 0.91 all kinds, jaw_open 0.94, brow_raise 0.82, blink 1.07, moving
  // points 1.24 % IOD, false δv 0.17 %; former 0.50, 0.39, 0.48, 0.10, 3.30 %, 0.15 %.
  EXPECT_GT(ga["all"], 0.8);
  EXPECT_GT(ga["jaw_open"], 0.85);
  EXPECT_GT(ga["brow_raise"], 0.75);
  EXPECT_GT(ga["blink"], 0.35);
  EXPECT_LT(a.meanErrorMovingPct, 1.8);
  EXPECT_LT(a.meanCrossTalkPct, 0.5);  // the larger reading is not bought with false motion
  EXPECT_GT(ga["all"] - gb["all"], 0.25);
  EXPECT_LT(a.meanErrorMovingPct, b.meanErrorMovingPct - 1.5);
}

// Blinks: the lids read from their edges (eyelid_profile.h) instead of LK, whose window at a
// lid point covers the lower lid and the squeezed eye and reads about half a blink.
TEST(PopulationExpressions, TestFaceBlinkReadsNearItsSizeWhereLkReadHalf) {
  TestFace t = testFace("voc001009_woman");
  if (!t.renderer) GTEST_SKIP() << "no tests/data/population in the source tree";
  for (const char* name : {"field_expressions", "field_expressions_head_motion"}) {
    const EvaluationResult a = evaluateCloning(*t.renderer, t.rig, fieldCase(name), now());
    const EvaluationResult b = evaluateCloning(*t.renderer, t.rig, fieldCase(name), lidsByLk());
    auto ga = gains(a), gb = gains(b);
    // Measured (CHM): blink 1.07 still / 1.14 moving, with LK 0.52 / 0.45; moving points 1.24 / 1.88 %
    // IOD (LK 1.35 / 1.99), false δv 0.175 / 1.239 % (LK 0.138 / 1.201). The goal is within 15 %.
    const bool moving = std::string(name) != "field_expressions";
    EXPECT_GT(ga["blink"], 0.85) << name;
    EXPECT_LT(ga["blink"], moving ? 1.2 : 1.15) << name;
    EXPECT_GT(ga["blink"] - gb["blink"], 0.3) << name;
    EXPECT_LE(a.meanErrorMovingPct, b.meanErrorMovingPct + 0.05) << name;  // not bought with error elsewhere
    EXPECT_LT(a.meanCrossTalkPct, b.meanCrossTalkPct + 0.1) << name;
  }
}

// Under head motion (yaw ±25°, pitch ±12°, translation) the false δv comes from the prior's
// depth (each millimetre wrong moves a point by sin(turn)) and the pose: the shape model fitted
// to this face (face_shape_model.h) and the face relief's pose are what remove it.
TEST(PopulationExpressions, TestFaceUnderHeadMotionKeepsFalseMotionNearOnePercent) {
  TestFace t = testFace("voc001009_woman");
  if (!t.renderer) GTEST_SKIP() << "no tests/data/population in the source tree";
  const EvaluationResult a = evaluateCloning(*t.renderer, t.rig, fieldCase("field_expressions_head_motion"), now());
  const EvaluationResult b = evaluateCloning(*t.renderer, t.rig, fieldCase("field_expressions_head_motion"), former());
  // Measured: now false δv 1.24 % IOD, moving points 1.88 %, gain 0.94, pose 1.9°; former
  // 2.61 %, 6.37 %, 0.51, 3.9°.
  EXPECT_EQ(a.lostFrames, 0);
  EXPECT_LT(a.meanCrossTalkPct, 1.6);
  EXPECT_LT(a.meanErrorMovingPct, 2.6);
  EXPECT_GT(a.gain, 0.8);
  EXPECT_LT(a.meanPoseErrorDeg, 2.5);
  EXPECT_LT(a.meanCrossTalkPct, 0.7 * b.meanCrossTalkPct);
  EXPECT_LT(a.meanErrorMovingPct, 0.6 * b.meanErrorMovingPct);
}

}  // namespace
}  // namespace fc
