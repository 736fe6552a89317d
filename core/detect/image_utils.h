#pragma once
// Small image helpers shared by the detectors (input checks, grey conversion, box maths).

#include <opencv2/core.hpp>

namespace fc::detail {

// 8-bit grey copy of an 8-bit 1-, 3- (BGR) or 4-channel (BGRA) image. Throws
// std::invalid_argument for an empty image or another depth: a detector fed the wrong
// type should say so, not return "no face".
cv::Mat toGrey(const cv::Mat& image);
// 8-bit BGR view/copy of the same inputs.
cv::Mat toBgr(const cv::Mat& image);

float intersectionOverUnion(const cv::Rect2f& a, const cv::Rect2f& b);

}  // namespace fc::detail
