#pragma once
// The image pyramid the Gauss–Newton registration runs on (coarse to fine, so that motions
// of many pixels at full resolution are a pixel or two at the top). Built with OpenCV's
// buildPyramid; gradients are computed only inside the region the head can be in, because
// full-frame Sobel costs more than the whole registration at 640×480.

#include "core/pose/head_pose.h"

#include <opencv2/core.hpp>

#include <vector>

namespace fc {

struct PyramidLevel {
  // CV_32F, 0..255, the level's pixels of the tracked region only: level pixel (u, v) is
  // gray(v − origin.y, u − origin.x). Reducing the whole frame cost more than the region
  // (and grows with the camera's resolution, the face does not).
  cv::Mat gray;
  cv::Point origin;
  cv::Mat gx, gy;        // CV_32F Sobel gradients (per pixel) of `gray` inside gradRoi only
  cv::Rect gradRoi;      // where gx/gy are defined, in this level's pixels
  PinholeCamera camera;  // intrinsics scaled to this level (the whole frame's)
  cv::Rect region() const { return {origin, gray.size()}; }  // level pixels held in gray
};

struct TrackingPyramid {
  std::vector<PyramidLevel> levels;  // [0] = full resolution
};

// frame: BGR/BGRA/grey 8-bit. roi: level-0 pixels where gradients are wanted (clipped).
// Only roi plus a margin is converted and reduced; inside gradRoi (and one pixel around it)
// every level equals the whole frame's pyramid exactly (the margin covers how far pyrDown's
// 5-tap kernel carries the region's border inward, 2 px at the third level).
// highPassSigmaPx > 0: every level is high-passed, gray − Gaussian(gray, σ_l) + 128 with σ_l
// = highPassSigmaPx / 2^l (the same size on the face at every level), so a light that moves
// across the face (its shading is smooth at that scale) changes the registered image less
// than the face's own detail does (issue 16's lighting case).
TrackingPyramid buildTrackingPyramid(const cv::Mat& frame, const PinholeCamera& cam, int levels,
                                     const cv::Rect& roi, double highPassSigmaPx = 0);

cv::Mat toGray8(const cv::Mat& frame);

// Bilinear sample of a CV_32F image; (x, y) must lie in [0, cols-1) × [0, rows-1).
// Hand-written because the registration samples three images at the same scattered
// points every iteration: one pass here beats building map matrices for cv::remap.
inline float sampleBilinear(const cv::Mat& img, float x, float y) {
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const float ax = x - x0, ay = y - y0;
  const float* r0 = img.ptr<float>(y0) + x0;
  const float* r1 = img.ptr<float>(y0 + 1) + x0;
  return (1 - ay) * ((1 - ax) * r0[0] + ax * r0[1]) + ay * ((1 - ax) * r1[0] + ax * r1[1]);
}

}  // namespace fc
