// The One-Euro filter: jitter at rest goes down, a fast movement is followed with little lag,
// and beta is what buys the lag back.
#include "core/clone/one_euro_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fc {
namespace {

constexpr double kFps = 30;

double stddev(const std::vector<double>& v) {
  double m = 0, s = 0;
  for (double x : v) m += x;
  m /= double(v.size());
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / double(v.size()));
}

TEST(OneEuroFilter, FirstSamplePassesThroughAndConstantStaysConstant) {
  OneEuroFilter f;
  EXPECT_DOUBLE_EQ(f.filter(0.25, 0.0), 0.25);
  for (int i = 1; i < 60; ++i) EXPECT_NEAR(f.filter(0.25, i / kFps), 0.25, 1e-12);
}

TEST(OneEuroFilter, CutsJitterOnAStillSignalByMoreThanHalf) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.01);  // 1 % IOD jitter
  OneEuroFilter f;
  std::vector<double> raw, out;
  for (int i = 0; i < 600; ++i) {
    const double x = 0.1 + noise(rng);
    raw.push_back(x);
    const double y = f.filter(x, i / kFps);
    if (i > 30) out.push_back(y);
  }
  EXPECT_LT(stddev(out), 0.5 * stddev(raw));
}

// A 0.2-IOD step (a mouth opening in one frame): frames until the output is within 10 %.
int framesToSettle(const OneEuroSettings& s) {
  OneEuroFilter f(s);
  for (int i = 0; i < 10; ++i) f.filter(0, i / kFps);
  for (int i = 10; i < 200; ++i)
    if (std::abs(f.filter(0.2, i / kFps) - 0.2) < 0.02) return i - 10;
  return 1000;
}

TEST(OneEuroFilter, BetaShortensTheLagAfterAFastMove) {
  OneEuroSettings slow;
  slow.beta = 0;
  const int lagNoBeta = framesToSettle(slow);
  const int lagDefault = framesToSettle(OneEuroSettings{});
  EXPECT_LT(lagDefault, lagNoBeta);
  EXPECT_LE(lagDefault, 3) << "the default settings should follow an expression within a few frames";
}

TEST(OneEuroFilterBank, FiltersEachCoefficientIndependently) {
  OneEuroFilterBank bank;
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(2, 3);
  bank.filter(x, 0);
  x(1, 2) = 1;  // only one coefficient moves
  const Eigen::MatrixXd y = bank.filter(x, 1 / kFps);
  EXPECT_GT(y(1, 2), 0.0);
  EXPECT_LT(y(1, 2), 1.0);
  EXPECT_DOUBLE_EQ(y(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(y(1, 1), 0.0);
}

}  // namespace
}  // namespace fc
