// FeatureTrackOptions::maskNoSurface: LK blind to the stabilised frame's pixels without a surface.
// A textured surface that moves up beside a black region that does not (the border beside an
// outer brow): with the mask the point follows the texture, without it the border holds it back
// (measured: 0.14 px off the texture's 3 px with the mask, 1.81 px without).
#include "core/clone/feature_tracker.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>

namespace fc {
namespace {

// Smooth random texture, 8-bit.
cv::Mat texture(cv::Size size, int seed) {
  cv::Mat noise(size, CV_32F);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(noise, noise, cv::Size(), 2.0);
  cv::Mat out;
  cv::normalize(noise, out, 30, 230, cv::NORM_MINMAX, CV_8U);
  return out;
}

// The frame: the texture shifted up by `up` pixels where x + y < 130 (the surface), black beyond.
cv::Mat frame(const cv::Mat& tex, double up, const cv::Mat& mask) {
  cv::Mat shifted;
  const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, 0, 0, 1, -up);
  cv::warpAffine(tex, shifted, m, tex.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  cv::Mat out(tex.size(), CV_8U, cv::Scalar(0));
  shifted.copyTo(out, mask);
  return out;
}

TEST(FeatureTrackerMask, PointBesideTheBlackBorderFollowsTheTextureOnlyWithTheMask) {
  const cv::Size size(140, 140);
  cv::Mat mask(size, CV_8U, cv::Scalar(0));
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      if (x + y < 130) mask.at<uchar>(y, x) = 255;
  const cv::Mat tex = texture(size, 7);
  const cv::Point2f start(62, 62);  // 4.2 px from the border along its normal
  const double up = 3;
  double err[2];
  for (int masked = 0; masked < 2; ++masked) {
    FeatureTrackOptions o;
    o.maskNoSurface = masked != 0;
    FeatureTracker t(o);
    t.reset(frame(tex, 0, mask), {start}, mask);
    cv::Point2f p;
    for (int k = 1; k <= 3; ++k) p = t.track(frame(tex, up * k / 3.0, mask))[0].position;
    err[masked] = std::hypot(p.x - start.x, p.y - (start.y - up));
  }
  RecordProperty("error_unmasked_px", std::to_string(err[0]));
  RecordProperty("error_masked_px", std::to_string(err[1]));
  EXPECT_LT(err[1], 0.5) << "masked";
  EXPECT_LT(err[1], err[0]) << "unmasked " << err[0];
}

}  // namespace
}  // namespace fc
