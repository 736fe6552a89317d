#pragma once
// Stage 3 of feature-point initialisation: each face part (eyes, brows, mouth) is searched
// near its current place by normalised cross-correlation with its template (part_templates.h)
// in the pose-normalised face crop (face_frame.h), over small shifts and, for the mouth,
// a few widths; the part's points follow the best match.
// Hand-written because no OpenCV routine places face parts without a trained landmark model
// (opencv_contrib's Facemark is not in Debian's OpenCV and needs weights we cannot ship);
// cv::matchTemplate does the correlation.

#include <vector>

#include <opencv2/core.hpp>

#include "core/detect/part_templates.h"

namespace fc {

struct LocalRefinementOptions {
  bool eyes = true, brows = true, mouth = true;
  double minCorrelation = 0.3;  // a weaker best match leaves the part where it was
};

struct PartMatch {
  std::string name;
  bool moved = false;
  double correlation = 0;
};

// `points` (16, extendedFeaturePoints() order, image pixels) are moved in place.
std::vector<PartMatch> refineFeaturePointsLocally(const cv::Mat& grey, std::vector<cv::Point2f>& points,
                                                  const PartTemplates& templates,
                                                  const LocalRefinementOptions& options = {});

}  // namespace fc
