// Ground truth rendered by fc_render (VTK, under Xvfb): the default avatar with known
// expressions made by its rig, with and without head motion. Bounds are the goals
// where the pipeline meets them with the pose stage out of the way (true poses), and the
// measured figures plus a margin elsewhere (docs/cloning.md has the full table).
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

TEST(CloneAccuracy, PureYawUpToThirtyDegreesKeepsMeanCrossTalkUnderTwoPercent) {
  Rendered r;
  const EvaluationResult e = evaluateCloning(r.renderer, r.rig, caseNamed("rotation_yaw30"));
  EXPECT_NEAR(e.maxRotationDeg, 30, 0.5);
  EXPECT_LT(e.meanCrossTalkPct, 2.0);      // the goal, on the mean; the p95 is not met (docs/cloning.md)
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

}  // namespace
}  // namespace fc
