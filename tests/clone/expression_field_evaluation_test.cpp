// The clone evaluation with expressions from core/synth's ExpressionField (issue 17) instead
// of the rig's own RBF, on the default avatar carrying a dark mouth cavity, true poses.
#include "core/clone/clone_evaluation.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/update_rig.h"
#include "core/synth/mouth_cavity.h"
#include "ui/render/vtk_synthetic_renderer.h"

#include <gtest/gtest.h>

namespace fc {
namespace {

struct WithCavity {
  AvatarMesh mesh = loadAvatarMesh(builtinAvatarPath());
  Rig rig = makeRig(mesh, builtinAvatarPath().string(),
                    seedCorrespondences(mesh.vertexCount(), landmarksPathFor(builtinAvatarPath())), WidthRule::Constant);
  VtkSyntheticRenderer renderer{MouthCavity().addTo(mesh)};
};

EvaluationCase named(const std::vector<EvaluationCase>& cases, const std::string& name) {
  for (const auto& c : cases)
    if (c.name == name) return c;
  throw std::invalid_argument(name);
}

// The truth is the field's: a mouth opening the pipeline follows at gain ≈ 1 on the avatar
// whose shape is also its face prior (a rig-made truth, or a render of the rest face, would
// not give that). Every kind gets its own gain, the combination too.
TEST(ExpressionFieldEvaluation, StillHeadGainPerKindAgainstTheFieldsTruth) {
  WithCavity w;
  EvaluationOptions exactPrior;
  exactPrior.analyser.fitShapePrior = false;  // the astronaut is the built-in prior's own mesh
  const EvaluationResult e = evaluateCloning(w.renderer, w.rig, named(fieldEvaluationCases(), "field_expressions"), exactPrior);
  EXPECT_GT(e.measuredFrames, 200);
  EXPECT_EQ(e.lostFrames, 0);
  const std::vector<std::string> kinds{"jaw_open", "smile", "brow_raise", "brow_down", "pucker", "blink",
                                       "jaw_open+smile+brow_raise"};
  ASSERT_EQ(e.gainPerExpression.size(), kinds.size());
  for (size_t i = 0; i < kinds.size(); ++i) EXPECT_EQ(e.gainPerExpression[i].first, kinds[i]);
  EXPECT_NEAR(e.gainPerExpression[0].second, 1.0, 0.1);  // jaw_open: measured 0.99
  EXPECT_GT(e.gain, 0.8);                                // all kinds: measured 0.93
  EXPECT_LT(e.meanCrossTalkPct, 0.5);                    // measured 0.16
}

// The rig-made cases still work when the render mesh carries the cavity (it follows the
// rig-deformed lips) and stay within the accuracy test's bound.
TEST(ExpressionFieldEvaluation, RigCasesRunOnACavityCarryingFace) {
  WithCavity w;
  const EvaluationResult e = evaluateCloning(w.renderer, w.rig, named(standardEvaluationCases(), "expressions"));
  EXPECT_GT(e.measuredFrames, 100);
  EXPECT_LT(e.meanErrorPct, 3.0);
  EXPECT_EQ(e.gainPerExpression.size(), 4u);  // smile, mouth_open, brow_raise, blink
}

}  // namespace
}  // namespace fc
