#pragma once
// The pose-normalised face frame used by the local search: "face units" put the subject's
// right eye centre at (−0.5, 0) and the left at (+0.5, 0), y down. A canonical crop samples
// the face in that frame at a fixed resolution, so a part looks the same size and level
// whatever the face's size or tilt in the image.

#include <complex>
#include <vector>

#include <opencv2/core.hpp>

namespace fc {

struct FaceFrame {
  using C = std::complex<double>;
  C a{1, 0}, mid{0, 0};  // image z = a · u + mid (u in face units, as complex x + iy)

  // From 16 feature points (extendedFeaturePoints() order): the eye centres are the means
  // of each eye's corners and lid points.
  static FaceFrame fromFeaturePoints(const std::vector<cv::Point2f>& points);
  cv::Point2f toImage(const cv::Point2d& units) const;
  cv::Point2d toUnits(const cv::Point2f& image) const;
};

constexpr double kCropScale = 64;            // crop pixels per face unit
constexpr double kCropOriginX = kCropScale;  // crop pixel of units (0, 0)
constexpr double kCropOriginY = 0.8 * kCropScale;
inline cv::Size canonicalCropSize() { return {int(2 * kCropScale), int(2.4 * kCropScale)}; }

// The grey image resampled in the face frame (canonicalCropSize(), bilinear).
cv::Mat canonicalCrop(const cv::Mat& grey, const FaceFrame& frame);
inline cv::Point2d unitsToCrop(const cv::Point2d& u) {
  return {u.x * kCropScale + kCropOriginX, u.y * kCropScale + kCropOriginY};
}
inline cv::Point2d cropToUnits(const cv::Point2d& c) {
  return {(c.x - kCropOriginX) / kCropScale, (c.y - kCropOriginY) / kCropScale};
}

}  // namespace fc
