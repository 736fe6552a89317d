// The paper's Fig. 2 experiment and the face comparison as tests: the behaviours asserted are
// the ones docs/width-rules.md relies on; the tables themselves come from width_rules_report.
#include "tests/rig/rig_test_util.h"
#include "tests/rig/width_experiment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace fc::experiment {
namespace {

TEST(Fig2Experiment, EveryRuleInterpolatesAndTheTableIsPrinted) {
  Fig2Options o;
  o.trials = 100;
  o.constantSigma = 0.4;
  const auto scores = runFig2(o, computedWidthRules());
  std::printf("| rule | RMS between centres | median trial | 4th–5th | ill-conditioned |\n");
  for (const auto& s : scores) {
    std::printf("| %s | %.4f | %.4f | %.4f | %d/%d |\n", widthRuleName(s.rule), s.rmsBetween, s.medianBetween,
                s.rmsGap45, s.illConditioned, s.trials);
    EXPECT_TRUE(std::isfinite(s.rmsBetween)) << widthRuleName(s.rule);
    EXPECT_LT(s.illConditioned, s.trials / 5) << widthRuleName(s.rule);
  }
  // Doing nothing would leave the points on the baseline: RMS of the curve ≈ 0.15/√2 ≈ 0.106.
  // A working interpolation must do far better in a typical trial, whatever its rule.
  for (const auto& s : scores) EXPECT_LT(s.medianBetween, 0.05) << widthRuleName(s.rule);
  // The centres themselves land on the curve.
  const Fig2Trial t = makeFig2Trial(o, 99);
  for (WidthRule r : computedWidthRules()) {
    const Fig2Result res = runFig2Trial(o, t, r);
    if (res.illConditioned) continue;
    for (int c : t.centres) EXPECT_NEAR(res.moved(c, 1), fig2Curve(o, t.rest(c, 0)), 1e-6) << widthRuleName(r);
  }
}

TEST(Fig2Experiment, OnALineTheTwoUnitCorrectReadingsCoincide) {
  // In 1D, exp(−d_M²/(2σ_M²)) with σ_M = max d_M equals exp(−r²/(2σ²)) with σ the length
  // to the same furthest point: the anisotropic and length readings must agree exactly.
  Fig2Options o;
  o.trials = 40;
  const auto s = runFig2(o, {WidthRule::MahalanobisLength, WidthRule::MahalanobisAnisotropic});
  EXPECT_NEAR(s[0].rmsBetween, s[1].rmsBetween, 1e-9 * (1 + s[0].rmsBetween));
}

TEST(Fig2Experiment, OnlyTheLiteralMahalanobisReadingChangesWithTheUnit) {
  Fig2Options a;
  a.trials = 60;
  Fig2Options b = a;
  b.length = 100;  // the same experiment in a unit 100× smaller
  const auto sa = runFig2(a, computedWidthRules()), sb = runFig2(b, computedWidthRules());
  for (size_t r = 0; r < sa.size(); ++r) {
    const double rel = std::abs(sa[r].medianBetween - sb[r].medianBetween) / sa[r].medianBetween;
    if (sa[r].rule == WidthRule::Mahalanobis)
      EXPECT_GT(rel, 1.0) << "literal reading should depend on the unit";
    else
      EXPECT_LT(rel, 1e-6) << widthRuleName(sa[r].rule);
  }
}

TEST(FaceSmile, TunedConstantBeatsDoingNothingAndLiteralReadingCollapsesInLargerUnits) {
  const AvatarMesh& mesh = test::defaultAvatar();
  const auto& corr = test::defaultCorrespondences();
  const double nothing = faceSmileBaseline(mesh, corr);
  EXPECT_GT(nothing, 0.5);
  const FaceScore constant = runFaceSmile(mesh, corr, WidthRule::Constant, 1.0, 8.0);
  EXPECT_LT(constant.rmsAll, 0.5 * nothing);
  // σ = a few "units": a local deformation in millimetres, a pin-prick per feature in a
  // unit 10× smaller — i.e. no better than doing nothing.
  const FaceScore mm = runFaceSmile(mesh, corr, WidthRule::Mahalanobis, 1.0);
  const FaceScore tenth = runFaceSmile(mesh, corr, WidthRule::Mahalanobis, 10.0);
  EXPECT_LT(mm.rmsAll, nothing);
  EXPECT_NEAR(tenth.rmsAll, nothing, 0.02 * nothing);
  // Unit-correct rules give the same error whatever the unit.
  for (WidthRule r : {WidthRule::MahalanobisLength, WidthRule::AverageDistance, WidthRule::Distribution}) {
    EXPECT_NEAR(runFaceSmile(mesh, corr, r, 1.0).rmsAll, runFaceSmile(mesh, corr, r, 10.0).rmsAll, 1e-6)
        << widthRuleName(r);
  }
}

}  // namespace
}  // namespace fc::experiment
