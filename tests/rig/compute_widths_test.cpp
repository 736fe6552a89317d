#include "core/rig/compute_widths.h"
#include "core/rig/recommended_settings.h"
#include "core/rig/rig_error.h"
#include "tests/rig/rig_test_util.h"

#include <gtest/gtest.h>

namespace fc {
namespace {

// Points 0..10 on the x axis; feature point at x = 2, one cluster.
struct Line {
  Positions pts = Positions::Zero(11, 3);
  std::vector<int> labels = std::vector<int>(11, 0);
  Line() {
    for (int i = 0; i <= 10; ++i) pts(i, 0) = i;
  }
};

TEST(ComputeWidths, MahalanobisReadingsOnALine) {
  Line l;
  const double sd = std::sqrt(10.0);  // variance of 0..10 is 10
  const auto lit = computeWidths(WidthRule::Mahalanobis, l.pts, {2}, l.labels);
  EXPECT_NEAR(lit[0].sigma, 8.0 / sd, 1e-9);  // furthest non-major point: x = 10
  EXPECT_EQ(lit[0].rule, WidthRule::Mahalanobis);
  const auto len = computeWidths(WidthRule::MahalanobisLength, l.pts, {2}, l.labels);
  EXPECT_NEAR(len[0].sigma, 8.0, 1e-9);
  EXPECT_TRUE(len[0].metric.isIdentity(0));
  const auto an = computeWidths(WidthRule::MahalanobisAnisotropic, l.pts, {2}, l.labels);
  EXPECT_NEAR(an[0].sigma, 8.0 / sd, 1e-9);
  EXPECT_NEAR(an[0].metric(0, 0), 0.1, 1e-9);
  EXPECT_GT(an[0].metric(1, 1), 1e5);  // the degenerate directions get the floored variance
}

TEST(ComputeWidths, GlobalRules) {
  Positions p = Positions::Zero(3, 3);
  p(1, 0) = 3;
  p(2, 1) = 4;  // a 3-4-5 triangle
  const std::vector<int> fv{0, 1, 2}, labels{0, 1, 2};
  WidthOptions o;
  o.constantSigma = 7;
  EXPECT_DOUBLE_EQ(computeWidths(WidthRule::Constant, p, fv, labels, o)[2].sigma, 7);
  EXPECT_NEAR(computeWidths(WidthRule::AverageDistance, p, fv, labels)[0].sigma, 4.0, 1e-12);
  const Eigen::RowVector3d c(1, 4.0 / 3, 0);
  const double rms = std::sqrt(((p.rowwise() - c).rowwise().squaredNorm()).mean());
  EXPECT_NEAR(computeWidths(WidthRule::Distribution, p, fv, labels)[1].sigma, rms, 1e-12);
  EXPECT_THROW(computeWidths(WidthRule::Manual, p, fv, labels), std::invalid_argument);
}

TEST(ComputeWidths, OnlyTheLiteralReadingDependsOnTheUnit) {
  const Positions rest = test::defaultAvatar().positions();
  const Rig rig = test::defaultRig();
  const auto fv = featureVertices(rig);
  for (WidthRule r : computedWidthRules()) {
    const auto a = computeWidths(r, rest, fv, rig.labels());
    const auto b = computeWidths(r, rest * 10.0, fv, rig.labels());
    for (size_t k = 0; k < a.size(); ++k) {
      if (a[k].rule == WidthRule::Constant) continue;  // a fixed number by design
      const bool unitless = r == WidthRule::Mahalanobis || r == WidthRule::MahalanobisAnisotropic;
      EXPECT_NEAR(b[k].sigma, (unitless ? 1.0 : 10.0) * a[k].sigma, 1e-9 * b[k].sigma) << widthRuleName(r) << " " << k;
    }
  }
}

TEST(ComputeWidths, RegionOfInfluenceShrinksTheClusterWidths) {
  KMeansOptions near;
  near.influenceRadius = 15;
  const Rig wide = test::defaultRig(WidthRule::MahalanobisLength);
  const Rig tight = test::defaultRig(WidthRule::MahalanobisLength, near);
  double sw = 0, st = 0;
  for (int k = 0; k < wide.featureCount(); ++k) {
    EXPECT_LE(tight.widths[size_t(k)].sigma, 15.0 + 1e-9);
    sw += wide.widths[size_t(k)].sigma;
    st += tight.widths[size_t(k)].sigma;
  }
  EXPECT_LT(st, 0.6 * sw);
}

TEST(ComputeWidths, TinyClusterFallsBackAndSaysSo) {
  Positions p = Positions::Zero(4, 3);
  p(1, 0) = 1;
  p(2, 0) = 2;
  p(3, 0) = 10;
  const auto w = computeWidths(WidthRule::MahalanobisLength, p, {0, 3}, {0, 0, 0, 1});
  EXPECT_EQ(w[0].rule, WidthRule::MahalanobisLength);
  EXPECT_NEAR(w[0].sigma, 2.0, 1e-12);
  EXPECT_EQ(w[1].rule, WidthRule::AverageDistance);  // cluster 1 is its feature point alone
  EXPECT_NEAR(w[1].sigma, 10.0, 1e-12);
}

TEST(RecommendedSettings, ScaleWithTheFace) {
  const Positions rest = test::defaultAvatar().positions();
  Rig rig;
  rig.correspondences = test::defaultCorrespondences();
  applyRecommendedSettings(rig, rest);
  EXPECT_EQ(rig.widthRule, WidthRule::Constant);
  EXPECT_NEAR(rig.widthOptions.constantSigma, 8.1, 1e-3);  // the eye corners are 90 units apart
  EXPECT_NEAR(rig.clustering.influenceRadius, 18.0, 1e-3);
  Rig big = rig;
  applyRecommendedSettings(big, rest * 10.0);
  EXPECT_NEAR(big.widthOptions.constantSigma, 10 * rig.widthOptions.constantSigma, 1e-9);
  Rig noEyes;  // no eye corners yet: the bounding box stands in for the face size
  noEyes.correspondences = {{0, 70}, {1, 107}};
  EXPECT_FALSE(eyeCornerDistance(noEyes, rest));
  applyRecommendedSettings(noEyes, rest);
  EXPECT_GT(noEyes.widthOptions.constantSigma, 4.0);
  EXPECT_LT(noEyes.widthOptions.constantSigma, 16.0);
}

}  // namespace
}  // namespace fc
