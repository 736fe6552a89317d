#pragma once
// Local evidence for the 4 mouth points from colour: lips are redder than the skin around
// them, which survives smiles and open mouths (where the grey-level lip line the templates
// look for is replaced by bright teeth). In the pose-normalised crop (face_frame.h), the
// pseudo-hue R/(R+G) around the current mouth is split by Otsu's threshold; the lip blob's
// left and right ends are the corners, its top and bottom at the middle the outer lip points.
// Hand-written because no OpenCV routine segments lips; OpenCV does the thresholding,
// morphology and connected components.

#include <vector>

#include <opencv2/core.hpp>

namespace fc {

struct LipColourResult {
  bool found = false;
  // The blob was accepted: its width and position are plausible against the current mouth.
  double widthRatio = 0;  // found width / current width
};

// `bgr`: the whole 8-bit colour image; `points` (16, extendedFeaturePoints() order, image
// pixels): the mouth points (8..11) are moved in place when a plausible lip blob is found.
// Grey images are left alone.
LipColourResult refineMouthByLipColour(const cv::Mat& bgr, std::vector<cv::Point2f>& points);

}  // namespace fc
