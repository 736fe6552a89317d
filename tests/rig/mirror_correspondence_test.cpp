#include "core/features/feature_points.h"
#include "core/rig/mirror_correspondence.h"
#include "tests/rig/rig_test_util.h"

#include <gtest/gtest.h>

namespace fc {
namespace {

int vertexOfFeature(const std::vector<Correspondence>& corr, int feature) {
  for (const auto& c : corr)
    if (c.feature == feature) return c.vertex;
  return -1;
}

TEST(MirrorCorrespondence, FittedPlaneMapsEveryPairOfTheDefaultAvatar) {
  const Positions rest = test::defaultAvatar().positions();
  const auto& corr = test::defaultCorrespondences();
  const SymmetryPlane plane = fitSymmetryPlane(rest, corr);
  EXPECT_GT(plane.normal.x(), 0.99);  // the midline is close to x = const, normal toward the left (+X)
  for (const auto& c : corr) {
    const Correspondence m = mirrorCorrespondence(c, rest, plane);
    EXPECT_EQ(m.feature, extendedFeaturePoints()[size_t(c.feature)].mirror);
    EXPECT_EQ(m.vertex, vertexOfFeature(corr, m.feature)) << extendedFeaturePoints()[size_t(c.feature)].name;
    // Mirroring twice comes back.
    EXPECT_EQ(mirrorCorrespondence(m, rest, plane).vertex, c.vertex);
  }
}

TEST(MirrorCorrespondence, MeanXPlaneIsOnlyApproximateOnATiltedHead) {
  // The default avatar keeps the photo's slight head tilt, so x = mean x lands near, not on,
  // the counterpart (measured: 6 of 16 exact, all within 10 units).
  const Positions rest = test::defaultAvatar().positions();
  const auto& corr = test::defaultCorrespondences();
  const SymmetryPlane plane = meanXSymmetryPlane(rest);
  EXPECT_NEAR(plane.offset, rest.col(0).mean(), 1e-12);
  int exact = 0;
  for (const auto& c : corr) {
    const Correspondence m = mirrorCorrespondence(c, rest, plane);
    const int want = vertexOfFeature(corr, m.feature);
    exact += m.vertex == want;
    EXPECT_LT((rest.row(m.vertex) - rest.row(want)).norm(), 10.0);
  }
  EXPECT_LT(exact, int(corr.size()));
}

TEST(MirrorCorrespondence, ExactOnASymmetricMeshAndAnyPlane) {
  // Points mirrored across an oblique plane: reflection returns the twin exactly.
  SymmetryPlane p;
  p.normal = Eigen::RowVector3d(1, 0.3, -0.2).normalized();
  p.offset = 2.0;
  Positions pts(6, 3);
  pts.row(0) << 5, 1, 0;
  pts.row(1) = p.reflect(pts.row(0));
  pts.row(2) << -3, 4, 2;
  pts.row(3) = p.reflect(pts.row(2));
  pts.row(4) << 0, -6, 1;
  pts.row(5) = p.reflect(pts.row(4));
  for (int i = 0; i < 6; ++i) EXPECT_EQ(mirrorVertex(pts, p, i), i ^ 1);
}

TEST(MirrorCorrespondence, FallsBackToMeanXWithoutPairs) {
  const Positions rest = test::defaultAvatar().positions();
  const SymmetryPlane p = fitSymmetryPlane(rest, {{9, 0}});  // a midline point only
  EXPECT_EQ(p.normal, Eigen::RowVector3d(1, 0, 0));
  EXPECT_NEAR(p.offset, rest.col(0).mean(), 1e-12);
}

}  // namespace
}  // namespace fc
