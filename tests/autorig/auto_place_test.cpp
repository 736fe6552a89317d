// Auto-placement (core/autorig) on faces whose true feature vertices are known: the built-in
// astronaut, the population's test faces and remeshed copies of them (other vertex order and
// density), a turned avatar (facing search), and Suzanne (stylised: it must say what it could
// not place rather than guess).
#include "tests/autorig/autorig_eval.h"
#include "tests/autorig/remeshed_copy.h"

#include "core/autorig/auto_place.h"
#include "core/autorig/combine_views.h"
#include "core/autorig/surface_pick.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/seed_correspondences.h"
#include "core/synth/face_population.h"
#include "core/synth/synthetic_head.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace fc {
namespace {

AvatarMesh astronaut() { return loadAvatarMesh(builtinAvatarPath("astronaut_face")); }

TEST(SurfacePick, TheRayThroughAVertexProjectionHitsTheSurfaceAtThatVertex) {
  const AvatarMesh m = astronaut();
  const SyntheticHead head(m);
  const PinholeCamera cam = PinholeCamera::forImage(512, 512);
  const HeadPose pose = HeadPose::fromEuler({15, -5, 3}, Eigen::Vector3d(0, 0, head.defaultDistanceMm(cam)));
  const ImagePoints p = head.projectVertices(nullptr, pose, cam);
  const SurfacePicker picker(head, pose, cam);
  const Positions rest = m.positions();
  for (int v : {1, 33, 263, 0, 17, 152}) {  // nose tip, eye corners, lips, chin: all facing the camera
    const auto hit = picker.pick(p(v, 0), p(v, 1));
    ASSERT_TRUE(hit) << v;
    EXPECT_LT((hit->mesh - rest.row(v).transpose()).norm(), 1e-6) << v;
    EXPECT_TRUE(hit->frontFacing) << v;
    EXPECT_EQ(nearestVertex(rest, hit->mesh), v);
  }
  EXPECT_FALSE(picker.pick(2, 2).has_value());  // the corner of the image is background
}

TEST(CombineViews, OneWrongViewIsOutvotedAndDisagreeingViewsLeaveThePointUnassigned) {
  const double iod = 90;
  std::vector<PointObservation> obs = {{{0, 0, 0}, 0.8, 0}, {{1, 0, 0}, 0.8, 1}, {{0, 1, 0}, 0.8, 2},
                                       {{40, 0, 0}, 0.8, 3}};
  const CombinedPoint c = combineViews(obs, iod, 4);
  ASSERT_TRUE(c.assigned);
  EXPECT_EQ(c.inliers, 3);
  EXPECT_LT(c.mesh.norm(), 1.0);
  EXPECT_LT(c.confidence, 0.8);  // the outlier view counts against it
  // Two views 20 mm (0.22 IOD) apart and nothing else: no majority, no guess.
  const CombinedPoint d = combineViews({{{0, 0, 0}, 0.9, 0}, {{20, 0, 0}, 0.9, 1}}, iod, 2);
  EXPECT_FALSE(d.assigned);
  EXPECT_FALSE(d.reason.empty());
  EXPECT_FALSE(combineViews({}, iod, 5).assigned);
}

TEST(AutoPlace, TheAstronautGetsTheVerticesOfItsLandmarksFile) {
  const AvatarMesh m = astronaut();
  std::atomic<int> calls{0};
  const AutoPlacement a = autoPlaceCorrespondences(m, {}, [&](double f, const std::string&) {
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
    ++calls;
    return true;
  });
  EXPECT_GT(calls.load(), 5);
  EXPECT_EQ(a.orientation.facingName(), "+Z");
  const auto truth = test::truePositions(landmarksPathFor(m.sourcePath), m.positions());
  const test::PlacementScore s = test::scorePlacement(a, m.positions(), truth);
  EXPECT_EQ(s.total, 16);
  EXPECT_GE(s.within005, 15);
  EXPECT_EQ(s.beyond015Unflagged, 0);
}

TEST(AutoPlace, CancellingStopsIt) {
  const AvatarMesh m = astronaut();
  int calls = 0;
  EXPECT_THROW(autoPlaceCorrespondences(m, {}, [&](double, const std::string&) { return ++calls < 3; }),
               AutoPlaceCancelled);
  EXPECT_EQ(calls, 3);
}

// The population's test faces (never used to choose a parameter) and a remeshed copy of each.
TEST(AutoPlace, PopulationTestFacesAndTheirRemeshedCopies) {
  const auto faces = populationSplit(readPopulation(defaultPopulationDir()), "test");
  ASSERT_GE(faces.size(), 6u);
  int within = 0, total = 0, unflagged = 0;
  double worst = 0;
  for (const auto& f : faces) {
    const AvatarMesh orig = loadAvatarMesh(f.mesh);
    const auto truth = test::truePositions(f.mesh.parent_path() / "landmarks.json", orig.positions());
    for (int copy = 0; copy < 2; ++copy) {
      const AvatarMesh m = copy ? test::remeshedCopy(orig, 2, 7) : orig;
      if (copy) ASSERT_GT(m.vertexCount(), 4 * orig.vertexCount());
      const AutoPlacement a = autoPlaceCorrespondences(m);
      EXPECT_EQ(a.orientation.facingName(), "+Z") << f.id;
      const test::PlacementScore s = test::scorePlacement(a, m.positions(), truth);
      within += s.within005, total += s.total, unflagged += s.beyond015Unflagged;
      worst = std::max(worst, s.worstIod);
      EXPECT_LT(s.meanIod, 0.05) << f.id << (copy ? " remeshed" : "");
    }
  }
  const double share = double(within) / double(total);
  RecordProperty("within_0_05_iod", std::to_string(share));
  // Measured 237/256 = 92.6 %, worst 0.160 IOD (docs/autorig.md; 233/256 = 91.0 % and 0.177 before
  // the reprojection refinement). The goal of 95 % is not reached (hopper: 20 of 32).
  EXPECT_GE(share, 0.915);
  EXPECT_EQ(unflagged, 0) << "a point beyond 0.15 IOD not flagged low-confidence";
  EXPECT_LT(worst, 0.17);
}

// A test face (never used to choose a parameter) whose outer brow end the casts get wrong: the
// front and pitched views' pixels land on the temple behind the brow, the turned view's on the
// brow, and the 3D median sides with the temple (0.161 IOD on the original, 0.142 on the copy,
// measured without the refinement). Refined by reprojection both are within 0.05 IOD.
TEST(AutoPlace, ReprojectionRefinesAnOutvotedBrowEndOnATestFace) {
  const auto faces = populationSplit(readPopulation(defaultPopulationDir()), "test");
  const auto it = std::find_if(faces.begin(), faces.end(), [](const PopulationFace& f) { return f.id == "voc004587_man"; });
  ASSERT_NE(it, faces.end());
  const AvatarMesh orig = loadAvatarMesh(it->mesh);
  const auto truth = test::truePositions(it->mesh.parent_path() / "landmarks.json", orig.positions());
  const int brow = *findFeaturePoint("eyebrow_outer_left");
  for (int copy = 0; copy < 2; ++copy) {
    const AvatarMesh m = copy ? test::remeshedCopy(orig, 2, 7) : orig;
    const PlacementViews views = renderPlacementViews(m);
    AutoPlaceOptions plain;
    plain.reprojection.enabled = false;
    const test::PlacementScore before = test::scorePlacement(placeFromViews(m, views, plain), m.positions(), truth);
    const test::PlacementScore after = test::scorePlacement(placeFromViews(m, views), m.positions(), truth);
    const auto error = [&](const test::PlacementScore& s) {
      for (const auto& e : s.points)
        if (e.feature == brow) return e.errorIod;
      return double(NAN);
    };
    EXPECT_GT(error(before), 0.10) << (copy ? "remeshed" : "original");  // the failure is still there to fix
    EXPECT_LE(error(after), 0.05) << (copy ? "remeshed" : "original");
    EXPECT_GE(after.within005, before.within005);
    EXPECT_EQ(after.beyond015Unflagged, 0);
  }
}

// A mesh whose face looks toward −X with +Y up: the facing search must find it and the points
// must be those of the unturned mesh.
TEST(AutoPlace, FindsTheFrontOfATurnedAvatar) {
  AvatarMesh m = astronaut();
  const Positions rest = m.positions();
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // +Z → −X
  m.setPositions(rest * turn.transpose());
  const AutoPlacement a = autoPlaceCorrespondences(m);
  EXPECT_EQ(a.orientation.facingName(), "-X");
  const auto truth = test::truePositions(landmarksPathFor(builtinAvatarPath("astronaut_face")), m.positions());
  const test::PlacementScore s = test::scorePlacement(a, m.positions(), truth);
  EXPECT_GE(s.within005, 14);
  EXPECT_EQ(s.beyond015Unflagged, 0);
}

// Suzanne is a monkey: whatever it finds, every point is either placed or named with a reason.
TEST(AutoPlace, SuzanneSaysWhatItCouldNotPlace) {
  const AvatarMesh m = loadAvatarMesh(builtinAvatarPath("suzanne"));
  const AutoPlacement a = autoPlaceCorrespondences(m);
  ASSERT_EQ(a.points.size(), 16u);
  for (const PlacedPoint& p : a.points) {
    if (p.vertex < 0) {
      EXPECT_FALSE(p.reason.empty());
      EXPECT_EQ(p.confidence, 0);
    } else {
      EXPECT_LT(p.vertex, m.vertexCount());
      EXPECT_GT(p.confidence, 0);
    }
  }
  std::set<int> used;
  for (const auto& c : a.correspondences()) EXPECT_TRUE(used.insert(c.vertex).second) << "two points on one vertex";
}

TEST(AutoPlace, AMeshWithoutTrianglesIsRefused) {
  AvatarMesh empty;
  EXPECT_THROW(autoPlaceCorrespondences(empty), std::invalid_argument);
}

}  // namespace
}  // namespace fc
