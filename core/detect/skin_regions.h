#pragma once
// Candidate face regions from the skin model (paper §2): back-projection, then morphology
// to close holes (eyes, mouth) and drop speckle, then connected components.

#include <vector>

#include <opencv2/core.hpp>

#include "core/detect/skin_model.h"

namespace fc {

struct SkinRegion {
  cv::Rect box;       // bounding box of the component, pixels
  int area = 0;       // skin pixels in the component
  float fill = 0;     // area / box area
};

struct SkinRegionOptions {
  int probabilityThreshold = 100;  // back-projection value (0..255) counted as skin
  double minAreaFraction = 0.002;  // components smaller than this fraction of the image are dropped
};

// Largest first.
std::vector<SkinRegion> findSkinRegions(const cv::Mat& bgr, const SkinModel& model,
                                        const SkinRegionOptions& options = {});
// The binary skin mask findSkinRegions works on (after morphology), for drawing and tests.
cv::Mat skinMask(const cv::Mat& bgr, const SkinModel& model, const SkinRegionOptions& options = {});

}  // namespace fc
