// Issue 17 on a face the tracking's parameters were NOT chosen on: a test face of the
// population (split = test in population.csv), rendered with the expression field and a dark
// mouth cavity, still head, the CHM's pose as in the product. The LK window and the landmark
// fusion were chosen on the training faces (docs/cloning.md, "Issue 17"); this asserts what
// they give here against the previous tracking (window 15, LK alone) on the same frames.
#include "core/clone/clone_evaluation.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/update_rig.h"
#include "core/synth/face_population.h"
#include "core/synth/mouth_cavity.h"
#include "ui/render/vtk_synthetic_renderer.h"

#include <gtest/gtest.h>

#include <map>

namespace fc {
namespace {

std::map<std::string, double> gains(const EvaluationResult& e) {
  std::map<std::string, double> g(e.gainPerExpression.begin(), e.gainPerExpression.end());
  g["all"] = e.gain;
  return g;
}

TEST(PopulationExpressions, TestFaceReadsExpressionsLargerThanTheFormerTracking) {
  const auto dir = defaultPopulationDir();
  if (dir.empty()) GTEST_SKIP() << "no tests/data/population in the source tree";
  const auto test = populationSplit(readPopulation(dir), "test");
  const auto face = std::find_if(test.begin(), test.end(), [](const PopulationFace& f) { return f.id == "voc001009_woman"; });
  ASSERT_NE(face, test.end()) << "voc001009_woman is no longer a test face";
  AvatarMesh mesh = loadAvatarMesh(face->mesh);
  const Rig rig = makeRig(mesh, face->mesh.string(), seedCorrespondences(mesh.vertexCount(), landmarksPathFor(face->mesh)),
                          WidthRule::Constant);
  VtkSyntheticRenderer renderer(MouthCavity().addTo(mesh));
  EvaluationCase still;
  for (const auto& c : fieldEvaluationCases())
    if (c.name == "field_expressions") still = c;

  EvaluationOptions now;
  now.poseFromTruth = false;
  EvaluationOptions before = now;
  before.analyser.lk.window = 15;
  before.analyser.fusion.enabled = false;
  const EvaluationResult a = evaluateCloning(renderer, rig, still, now);
  const EvaluationResult b = evaluateCloning(renderer, rig, still, before);
  auto ga = gains(a), gb = gains(b);
  // Measured (CHM): now 0.87 all kinds, jaw_open 0.91, brow_raise 0.97, blink 0.50, moving
  // points 1.44 % IOD; before 0.50, 0.39, 0.48, 0.10, 3.30 %.
  EXPECT_GT(ga["all"], 0.78);
  EXPECT_GT(ga["jaw_open"], 0.8);
  EXPECT_GT(ga["brow_raise"], 0.85);
  EXPECT_GT(ga["blink"], 0.35);
  EXPECT_LT(a.meanErrorMovingPct, 2.0);
  EXPECT_LT(a.meanCrossTalkPct, 0.5);  // measured 0.15: the larger reading is not bought with false motion
  EXPECT_GT(ga["all"] - gb["all"], 0.2);
  EXPECT_LT(a.meanErrorMovingPct, b.meanErrorMovingPct - 1.0);
}

}  // namespace
}  // namespace fc
