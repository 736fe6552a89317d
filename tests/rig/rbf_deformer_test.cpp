#include "core/rig/rbf_deformer.h"
#include "core/rig/rig_error.h"
#include "tests/rig/rig_test_util.h"

#include <gtest/gtest.h>

#include <random>

namespace fc {
namespace {

FeatureDisplacements randomDisplacements(int k, unsigned seed, double scale = 5.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  FeatureDisplacements d(k, 3);
  for (int i = 0; i < k; ++i)
    for (int c = 0; c < 3; ++c) d(i, c) = u(rng);
  return d;
}

RbfBasis isotropic(const Positions& centres, double sigma) {
  RbfBasis b;
  b.centres = centres;
  b.sigma.assign(size_t(centres.rows()), sigma);
  return b;
}

TEST(RbfDeformer, InterpolatesTheFeaturePointsForEveryRuleAndPolynomial) {
  const Positions rest = test::defaultAvatar().positions();
  KMeansOptions km;
  km.influenceRadius = 18;
  for (WidthRule rule : {WidthRule::MahalanobisLength, WidthRule::MahalanobisAnisotropic, WidthRule::Constant,
                         WidthRule::Distribution}) {
    Rig rig = test::defaultRig(rule, km);
    rig.widthOptions.constantSigma = 8;
    recomputeWidths(rig, rest);
    for (int degree : {-1, 0, 1}) {
      RbfOptions opt;
      opt.polynomialDegree = degree;
      opt.conditionLimit = 1e14;
      const RbfDeformer def(rest, rigBasis(rig, rest), opt);
      const FeatureDisplacements d = randomDisplacements(rig.featureCount(), 7u + unsigned(degree));
      const Positions at = def.displacementAt(rigBasis(rig, rest).centres, d);
      EXPECT_LT((at - d).cwiseAbs().maxCoeff(), 1e-6) << widthRuleName(rule) << " degree " << degree;
      // The float per-frame path: the same to float precision at the feature vertices.
      const Positions moved = def.deform(d);
      for (int k = 0; k < rig.featureCount(); ++k) {
        const int v = rig.correspondences[size_t(k)].vertex;
        EXPECT_LT((moved.row(v) - rest.row(v) - d.row(k)).norm(), 2e-3) << widthRuleName(rule) << " k=" << k;
      }
    }
  }
}

TEST(RbfDeformer, ZeroDisplacementLeavesTheMeshUnchanged) {
  const Positions rest = test::defaultAvatar().positions();
  const Rig rig = test::defaultRig();
  const RbfDeformer def(rest, rigBasis(rig, rest), RbfOptions{-1, 1e14});
  PositionsF out;
  def.deform(FeatureDisplacementsF::Zero(rig.featureCount(), 3), out);
  EXPECT_EQ(out, def.restF());
  EXPECT_LT((out.cast<double>() - rest).cwiseAbs().maxCoeff(), 1e-4);  // float rounding of the rest mesh only
}

TEST(RbfDeformer, WeightRowOfACentreIsItsUnitVector) {
  const Positions rest = test::defaultAvatar().positions();
  const Rig rig = test::defaultRig(WidthRule::Constant);
  const RbfDeformer def(rest, rigBasis(rig, rest));
  for (int k = 0; k < rig.featureCount(); ++k) {
    Eigen::RowVectorXf e = Eigen::RowVectorXf::Zero(rig.featureCount());
    e[k] = 1;
    EXPECT_LT((def.weights().row(rig.correspondences[size_t(k)].vertex) - e).cwiseAbs().maxCoeff(), 1e-4);
  }
}

TEST(RbfDeformer, WiderWidthReachesFurther) {
  // One centre moved: the displacement at a point 20 units away grows with σ, and for a
  // fixed σ falls off with distance.
  Positions centres(1, 3);
  centres << 0, 0, 0;
  Positions probes(3, 3);
  probes << 5, 0, 0, 10, 0, 0, 20, 0, 0;
  FeatureDisplacements d(1, 3);
  d << 0, 1, 0;
  double previous = 0;
  for (double sigma : {4.0, 8.0, 16.0, 32.0}) {
    const Positions got = RbfDeformer(centres, isotropic(centres, sigma)).displacementAt(probes, d);
    EXPECT_GT(got(2, 1), previous) << "σ=" << sigma;
    EXPECT_GT(got(0, 1), got(1, 1));
    EXPECT_GT(got(1, 1), got(2, 1));
    EXPECT_NEAR(got(2, 1), std::exp(-400.0 / (2 * sigma * sigma)), 1e-12);
    previous = got(2, 1);
  }
}

TEST(RbfDeformer, AnisotropicMetricStretchesInfluenceAlongTheLongAxis) {
  Positions centres(1, 3);
  centres << 0, 0, 0;
  RbfBasis b = isotropic(centres, 1.0);
  b.metric = {Eigen::Vector3d(1.0 / 100, 1.0 / 4, 1.0).asDiagonal()};  // S = diag(100, 4, 1)
  Positions probes(2, 3);
  probes << 10, 0, 0, 0, 10, 0;
  FeatureDisplacements d(1, 3);
  d << 0, 0, 1;
  const Positions got = RbfDeformer(centres, b).displacementAt(probes, d);
  EXPECT_NEAR(got(0, 2), std::exp(-0.5), 1e-12);  // one standard deviation along x
  EXPECT_NEAR(got(1, 2), std::exp(-12.5), 1e-12);  // five along y
}

TEST(RbfDeformer, AffinePolynomialReproducesAnAffineMotion) {
  const Positions rest = test::defaultAvatar().positions();
  const Rig rig = test::defaultRig(WidthRule::Constant);
  const RbfBasis b = rigBasis(rig, rest);
  Eigen::Matrix3d a;
  a << 0.02, -0.01, 0.0, 0.01, 0.03, 0.0, 0.0, 0.0, -0.02;
  const Eigen::RowVector3d t(1.5, -2.0, 0.5);
  FeatureDisplacements d(rig.featureCount(), 3);
  for (int k = 0; k < rig.featureCount(); ++k) d.row(k) = b.centres.row(k) * a.transpose() + t;
  const Positions got = RbfDeformer(rest, b, RbfOptions{1, 1e14}).displacementAt(rest, d);
  const Positions want = (rest * a.transpose()).rowwise() + t;
  EXPECT_LT((got - want).cwiseAbs().maxCoeff(), 1e-6);
  // Without the polynomial the far vertices fall back to zero: the term matters.
  const Positions none = RbfDeformer(rest, b).displacementAt(rest, d);
  EXPECT_GT((none - want).cwiseAbs().maxCoeff(), 1.0);
}

TEST(RbfDeformer, IllConditionedSystemsAreReported) {
  Positions two(2, 3);
  two << 0, 0, 0, 1e-9, 0, 0;  // two feature points on (almost) one spot
  EXPECT_THROW(RbfDeformer(two, isotropic(two, 5.0)), RbfConditionError);
  const Positions rest = test::defaultAvatar().positions();
  const Rig rig = test::defaultRig();
  try {
    RbfDeformer(rest, isotropic(rigBasis(rig, rest).centres, 1e5));  // Gaussians indistinguishable
    FAIL() << "expected RbfConditionError";
  } catch (const RbfConditionError& e) {
    EXPECT_GT(e.conditionNumber(), 1e10);
    EXPECT_NE(std::string(e.what()).find("ill-conditioned"), std::string::npos);
  }
  const RbfDeformer ok(rest, isotropic(rigBasis(rig, rest).centres, 8.0));
  EXPECT_LT(ok.conditionNumber(), 1e3);
}

TEST(RbfDeformer, FrameKernelMatchesTheMatrixProduct) {
  // 467 vertices: not a multiple of the kernel's 8-vertex block, so the tail block is exercised.
  const Positions rest = test::defaultAvatar().positions().topRows(467);
  const Rig rig = test::defaultRig(WidthRule::Constant);
  const RbfDeformer def(rest, rigBasis(rig, test::defaultAvatar().positions()));
  const FeatureDisplacementsF d = randomDisplacements(rig.featureCount(), 5).cast<float>();
  PositionsF out(3, 3);  // wrong size on purpose: deform resizes
  def.deform(d, out);
  ASSERT_EQ(out.rows(), 467);
  const PositionsF want = def.restF() + def.weights() * d;
  EXPECT_LT((out - want).cwiseAbs().maxCoeff(), 1e-4f);
}

TEST(RbfDeformer, RejectsBadInput) {
  Positions c(1, 3);
  c << 0, 0, 0;
  EXPECT_THROW(RbfDeformer(c, isotropic(c, 0.0)), std::invalid_argument);
  EXPECT_THROW(RbfDeformer(c, isotropic(c, 1.0), RbfOptions{2, 1e10}), std::invalid_argument);
  const RbfDeformer def(c, isotropic(c, 1.0));
  PositionsF out;
  EXPECT_THROW(def.deform(FeatureDisplacementsF::Zero(2, 3), out), std::invalid_argument);
}

}  // namespace
}  // namespace fc
