// The shading field fitted on hand-made samples: a known field is recovered up to its mean,
// an occluder's samples with zero weight do not move it, and a degenerate input gives no field.
#include "core/track/shading_field.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>

namespace fc {
namespace {

struct Samples {
  std::vector<float> frame, templ, weight;
  std::vector<Eigen::Vector3f> normal;
};

// n points on a half cylinder seen from the front; templ random texture; frame = field · templ.
Samples make(int n, double c0, double cx, double cy, uint64_t seed) {
  Samples s;
  cv::RNG rng(seed);
  for (int k = 0; k < n; ++k) {
    const double th = rng.uniform(-1.2, 1.2), y = rng.uniform(-0.6, 0.6);
    const Eigen::Vector3f nrm = Eigen::Vector3f(float(std::sin(th)), float(y), float(-std::cos(th))).normalized();
    const float t = float(rng.uniform(40.0, 200.0));
    s.normal.push_back(nrm);
    s.templ.push_back(t);
    s.frame.push_back(float((c0 + cx * nrm.x() + cy * nrm.y()) * t));
    s.weight.push_back(1);
  }
  return s;
}

TEST(ShadingField, RecoversAKnownFieldUpToItsMean) {
  const Samples s = make(800, 1.0, 0.4, -0.2, 3);
  ShadingFieldOptions o;
  o.basis = 3;
  const std::vector<float> f = fitShadingField(s.frame, s.templ, s.normal, s.weight, o);
  ASSERT_EQ(f.size(), s.frame.size());
  double mean = 0;
  for (size_t k = 0; k < f.size(); ++k) mean += 1.0 + 0.4 * s.normal[k].x() - 0.2 * s.normal[k].y();
  mean /= f.size();
  for (size_t k = 0; k < f.size(); ++k)
    EXPECT_NEAR(f[k], (1.0 + 0.4 * s.normal[k].x() - 0.2 * s.normal[k].y()) / mean, 1e-3);
}

TEST(ShadingField, ZeroWeightSamplesDoNotMoveIt) {
  Samples s = make(800, 1.0, 0.3, 0.0, 4);
  for (size_t k = 0; k < 300; ++k) s.frame[k] = 250, s.weight[k] = 0;  // an occluder, weighted out
  ShadingFieldOptions o;
  o.basis = 4;
  const std::vector<float> f = fitShadingField(s.frame, s.templ, s.normal, s.weight, o);
  double maxDev = 0, mean = 0;
  int m = 0;
  for (size_t k = 300; k < f.size(); ++k) mean += 1.0 + 0.3 * s.normal[k].x(), ++m;
  mean /= m;
  for (size_t k = 300; k < f.size(); ++k)
    maxDev = std::max(maxDev, std::abs(f[k] - (1.0 + 0.3 * s.normal[k].x()) / mean));
  EXPECT_LT(maxDev, 1e-3);
}

// An opening mouth: a dark patch low on the face, with full weight (the registration's weights
// start at 1 on every pyramid level). The fit's own robust passes keep it from tilting the field
// along ny, which is what a nod looks like; a plain fit tilts.
TEST(ShadingField, ADarkCavityDoesNotTiltTheField) {
  Samples s = make(1000, 1.0, 0.0, 0.0, 8);  // no shading at all
  for (size_t k = 0; k < s.frame.size(); ++k)
    if (s.normal[k].y() > 0.3 && std::abs(s.normal[k].x()) < 0.4) s.frame[k] = 8;  // the cavity
  ShadingFieldOptions o;
  o.basis = 3;
  const auto spread = [&](const std::vector<float>& f) {
    float lo = 10, hi = 0;
    for (float v : f) lo = std::min(lo, v), hi = std::max(hi, v);
    return hi - lo;
  };
  const float robust = spread(fitShadingField(s.frame, s.templ, s.normal, s.weight, o));
  o.robustPasses = 0;
  const float plain = spread(fitShadingField(s.frame, s.templ, s.normal, s.weight, o));
  EXPECT_LT(robust, 0.02f);
  EXPECT_GT(plain, 5 * robust);
}

TEST(ShadingField, NoneOrTooFewSamplesGiveOnes) {
  const Samples s = make(30, 1.0, 0.5, 0.0, 5);
  ShadingFieldOptions o;
  o.basis = 3;  // 30 samples < minSamples
  for (float v : fitShadingField(s.frame, s.templ, s.normal, s.weight, o)) EXPECT_EQ(v, 1.0f);
  const Samples big = make(500, 1.0, 0.5, 0.0, 6);
  o.basis = 0;
  for (float v : fitShadingField(big.frame, big.templ, big.normal, big.weight, o)) EXPECT_EQ(v, 1.0f);
}

TEST(ShadingField, AFieldThatWouldTurnNegativeIsClamped) {
  const Samples s = make(600, 0.2, 1.0, 0.0, 7);  // 0.2 + nx: negative on the left side
  ShadingFieldOptions o;
  o.basis = 3;
  for (float v : fitShadingField(s.frame, s.templ, s.normal, s.weight, o)) {
    EXPECT_GE(v, float(o.minField) - 1e-6f);
    EXPECT_LE(v, float(1 / o.minField) + 1e-4f);
  }
}

}  // namespace
}  // namespace fc
