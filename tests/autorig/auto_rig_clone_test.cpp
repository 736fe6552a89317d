// A rig made by auto-placement clones as well as one made from landmarks.json (issue 19): the
// same clone evaluation (core/clone's evaluateCloning, the expression field's still-head case,
// true head pose so only the rig differs) on two test faces of the population, drawn by the CPU
// renderer with the dark mouth cavity. docs/autorig.md has the VTK renderer's figures.
#include "core/autorig/auto_place.h"
#include "core/clone/clone_evaluation.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/update_rig.h"
#include "core/synth/face_population.h"
#include "core/synth/mouth_cavity.h"
#include "core/synth/raster_synthetic_renderer.h"

#include <gtest/gtest.h>

namespace fc {
namespace {

class AutoRigClones : public ::testing::TestWithParam<std::string> {};

TEST_P(AutoRigClones, AsWellAsTheLandmarksRig) {
  const auto test = populationSplit(readPopulation(defaultPopulationDir()), "test");
  const auto face = std::find_if(test.begin(), test.end(), [](const PopulationFace& f) { return f.id == GetParam(); });
  ASSERT_NE(face, test.end()) << GetParam() << " is no longer a test face";
  const AvatarMesh mesh = loadAvatarMesh(face->mesh);
  const Rig fromFile = makeRig(mesh, face->mesh.string(),
                               seedCorrespondences(mesh.vertexCount(), landmarksPathFor(face->mesh)), WidthRule::Constant);
  const AutoPlacement placed = autoPlaceCorrespondences(mesh);
  ASSERT_EQ(placed.assignedCount(), 16);
  const Rig automatic = makeRig(mesh, face->mesh.string(), placed.correspondences(), WidthRule::Constant);
  RasterSyntheticRenderer renderer(MouthCavity().addTo(AvatarMesh(mesh)));
  EvaluationCase still;
  for (const auto& c : fieldEvaluationCases())
    if (c.name == "field_expressions") still = c;
  const EvaluationResult a = evaluateCloning(renderer, fromFile, still);
  const EvaluationResult b = evaluateCloning(renderer, automatic, still);
  RecordProperty("landmarks_error_pct", std::to_string(a.meanErrorPct));
  RecordProperty("auto_error_pct", std::to_string(b.meanErrorPct));
  RecordProperty("landmarks_gain", std::to_string(a.gain));
  RecordProperty("auto_gain", std::to_string(b.gain));
  EXPECT_EQ(b.lostFrames, a.lostFrames);
  EXPECT_LT(b.meanErrorPct, a.meanErrorPct + 0.15) << "landmarks " << a.meanErrorPct << " auto " << b.meanErrorPct;
  EXPECT_NEAR(b.gain, a.gain, 0.08) << "landmarks " << a.gain << " auto " << b.gain;
  EXPECT_LT(b.meanCrossTalkPct, a.meanCrossTalkPct + 0.1);
}

// One face keeps the suite short (≈ 30 s here); voc002506_middle measured the same way: docs/autorig.md.
INSTANTIATE_TEST_SUITE_P(TestFaces, AutoRigClones, ::testing::Values("voc001009_woman"));

}  // namespace
}  // namespace fc
