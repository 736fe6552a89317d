// FeatureTrackOptions::mouthCornerExtrapolationWindow: a motion that peaks at the mouth corner
// (a smile's, a pucker's) is read by LK's 9 px window as the mean of what the window covers;
// the second, wider match extrapolates to the peak. A motion that is the same everywhere (a
// pose error) must come out as it went in.
#include "core/clone/feature_tracker.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/features/feature_points.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace fc {
namespace {

cv::Mat texture(cv::Size size, int seed) {
  cv::Mat noise(size, CV_32F);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(noise, noise, cv::Size(), 2.5);
  cv::Mat out;
  cv::normalize(noise, out, 30, 230, cv::NORM_MINMAX, CV_8U);
  return out;
}

// The texture moved by the field d(x) = peak · exp(−|x − centre|² / 2σ²) (+ `uniform`): each
// output pixel x samples the texture at the x₀ with x₀ + d(x₀) = x (fixed-point iteration).
cv::Mat moved(const cv::Mat& tex, cv::Point2f centre, cv::Point2f peak, double sigma, cv::Point2f uniform) {
  cv::Mat mapX(tex.size(), CV_32F), mapY(tex.size(), CV_32F);
  for (int y = 0; y < tex.rows; ++y)
    for (int x = 0; x < tex.cols; ++x) {
      const cv::Point2f here{float(x), float(y)};
      cv::Point2f x0 = here;
      for (int it = 0; it < 20; ++it) {
        const cv::Point2f r = x0 - centre;
        const float g = float(std::exp(-0.5 * (r.x * r.x + r.y * r.y) / (sigma * sigma)));
        x0 = here - g * peak - uniform;
      }
      mapX.at<float>(y, x) = x0.x;
      mapY.at<float>(y, x) = x0.y;
    }
  cv::Mat out;
  cv::remap(tex, out, mapX, mapY, cv::INTER_CUBIC, cv::BORDER_REFLECT);
  return out;
}

// The two mouth corners' motion read after three frames of the field, per option.
std::vector<cv::Point2f> readCorners(const cv::Mat& tex, const std::vector<cv::Point2f>& corners, cv::Point2f peak,
                                     double sigma, cv::Point2f uniform, int extrapolationWindow) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<cv::Point2f> neutral(extendedFeaturePoints().size(), cv::Point2f(nan, nan));
  neutral[kMouthCornerRight] = corners[0];
  neutral[kMouthCornerLeft] = corners[1];
  FeatureTrackOptions o;
  o.mouthCornerExtrapolationWindow = extrapolationWindow;
  FeatureTracker t(o);
  t.reset(tex, neutral);
  cv::Mat frame = tex;
  for (int k = 1; k <= 3; ++k) {
    // Both corners carry the same peaked field (one bump each).
    frame = tex;
    for (const cv::Point2f& c : corners) frame = moved(frame, c, peak * (k / 3.f), sigma, cv::Point2f(0, 0));
    if (uniform != cv::Point2f(0, 0)) frame = moved(frame, corners[0], cv::Point2f(0, 0), sigma, uniform * (k / 3.f));
    t.track(frame);
  }
  return {t.points()[kMouthCornerRight].position - corners[0], t.points()[kMouthCornerLeft].position - corners[1]};
}

double gainAlong(const std::vector<cv::Point2f>& read, cv::Point2f truth) {
  double g = 0;
  for (const cv::Point2f& d : read) g += d.dot(truth) / truth.dot(truth) / double(read.size());
  return g;
}

TEST(FeatureTrackerExtrapolation, APeakedMotionAtTheMouthCornerIsReadAtItsSizeOnlyWithTheWiderMatch) {
  const cv::Mat tex = texture(cv::Size(320, 240), 11);
  const std::vector<cv::Point2f> corners{{110, 120}, {210, 120}};
  const cv::Point2f peak(4, -3);  // a smile's corner: out and up, ≈ 0.08 IOD at 63 px per IOD
  const double sigma = 6;         // the cheek's fall-off of the population's smile (0.1 IOD)
  const double plain = gainAlong(readCorners(tex, corners, peak, sigma, {0, 0}, 0), peak);
  const double extrapolated = gainAlong(readCorners(tex, corners, peak, sigma, {0, 0}, 13), peak);
  RecordProperty("gain_window_9", std::to_string(plain));
  RecordProperty("gain_extrapolated", std::to_string(extrapolated));
  EXPECT_LT(plain, 0.9);                    // measured 0.84
  EXPECT_GT(extrapolated, plain + 0.08);    // measured 0.98
  EXPECT_LT(extrapolated, 1.05);            // and it is not over-read
}

TEST(FeatureTrackerExtrapolation, AMotionThatIsTheSameEverywhereComesOutUnchanged) {
  const cv::Mat tex = texture(cv::Size(320, 240), 12);
  const std::vector<cv::Point2f> corners{{110, 120}, {210, 120}};
  const cv::Point2f shift(2.5f, -1.5f);
  for (int w : {0, 13}) {
    const auto read = readCorners(tex, corners, {0, 0}, 6, shift, w);
    for (const cv::Point2f& d : read) {
      EXPECT_NEAR(d.x, shift.x, 0.1) << "window " << w;
      EXPECT_NEAR(d.y, shift.y, 0.1) << "window " << w;
    }
  }
}

}  // namespace
}  // namespace fc
