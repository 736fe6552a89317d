#include "core/synth/cluttered_background.h"

#include <gtest/gtest.h>
#include <cstdint>
#include <opencv2/imgproc.hpp>

namespace fc {
namespace {

TEST(ClutteredBackground, SameSeedSameImageOtherSeedOtherImage) {
  const cv::Mat a = clutteredBackground({640, 480}, 11), b = clutteredBackground({640, 480}, 11);
  const cv::Mat c = clutteredBackground({640, 480}, 12);
  ASSERT_EQ(a.type(), CV_8UC3);
  ASSERT_EQ(a.size(), cv::Size(640, 480));
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1) / a.total(), 20.0);
}

TEST(ClutteredBackground, IsClutteredNotFlat) {
  const cv::Mat bg = clutteredBackground({640, 480}, 5);
  cv::Mat gray, edges;
  cv::cvtColor(bg, gray, cv::COLOR_BGR2GRAY);
  cv::Scalar mean, stddev;
  cv::meanStdDev(gray, mean, stddev);
  EXPECT_GT(stddev[0], 20.0);
  cv::Canny(gray, edges, 50, 150);
  EXPECT_GT(cv::countNonZero(edges), 0.03 * bg.total()) << "plenty of strong edges for a tracker to be fooled by";
}

}  // namespace
}  // namespace fc

// The picture a seed gives must not depend on the compiler: gcc's Release build and the
// clang sanitizer build (scripts/ci-sanitizers.sh) both run this test, and measured figures
// (docs/head-pose.md) are taken on these backgrounds. The hash was taken with gcc 12 before
// the RNG draws were put one per statement; clang gave another picture then.
TEST(ClutteredBackground, SamePictureUnderEveryCompiler) {
  const cv::Mat m = fc::clutteredBackground({640, 480}, 42);
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the pixel bytes
  for (size_t i = 0; i < m.total() * m.elemSize(); ++i) {
    h ^= m.data[i];
    h *= 1099511628211ull;
  }
  EXPECT_EQ(h, 0x3d0574d492318285ull);
}
