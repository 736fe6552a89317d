#pragma once
// The hand-sized occluder drawn over a synthetic frame (the paper's "partial occlusion by a
// hand"). It enters from the image's right at the face's height and is placed so that it
// hides a requested fraction of the face's silhouette: the harness states occlusion as "30%
// of the face hidden", which is measurable, instead of as a screen position.

#include <opencv2/core.hpp>

namespace fc {

struct Occluder {
  cv::Point2d centre;   // pixels
  cv::Size2d axes;      // ellipse half-axes, pixels
  bool visible = false;
};

// Hand size in mm (palm with fingers, seen flat); projected at the head's depth.
constexpr double kHandWidthMm = 90.0;
constexpr double kHandHeightMm = 180.0;

// faceMask: CV_8U, 255 on the face (SyntheticHead::silhouette). handSizePx: full width and
// height. Finds by bisection the horizontal position at which the hand hides `fraction` of
// the face's pixels (or as close as a hand entering from the right can get).
Occluder placeOccluder(const cv::Mat& faceMask, cv::Size2d handSizePx, double fraction);

// Filled mask (255) of the occluder's shape, faceMask-sized.
cv::Mat occluderMask(cv::Size size, const Occluder& occluder);

// Fraction of faceMask's pixels the occluder covers.
double occludedFraction(const cv::Mat& faceMask, const Occluder& occluder);

// Draw it: a skin-toned, shaded palm with finger creases (so it has texture of its own).
void drawOccluder(cv::Mat& bgr, const Occluder& occluder);

}  // namespace fc
