#include "core/detect/skin_regions.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

namespace fc {

cv::Mat skinMask(const cv::Mat& bgr, const SkinModel& model, const SkinRegionOptions& options) {
  cv::Mat p = model.backProject(bgr);
  // Light smoothing first: JPEG chroma is subsampled, so single-pixel decisions are noisy.
  cv::GaussianBlur(p, p, cv::Size(5, 5), 0);
  cv::Mat mask;
  cv::threshold(p, mask, options.probabilityThreshold, 255, cv::THRESH_BINARY);
  // Kernel sizes follow the image size so a 160×120 webcam frame and a 640×480 one behave alike.
  const int k = std::max(3, (std::min(bgr.cols, bgr.rows) / 80) | 1);
  const cv::Mat open = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k));
  const cv::Mat close = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * k + 1, 2 * k + 1));
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, open);
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, close);
  return mask;
}

std::vector<SkinRegion> findSkinRegions(const cv::Mat& bgr, const SkinModel& model,
                                        const SkinRegionOptions& options) {
  const cv::Mat mask = skinMask(bgr, model, options);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  const int minArea = std::max(16, int(options.minAreaFraction * bgr.cols * bgr.rows));
  std::vector<SkinRegion> out;
  for (int i = 1; i < n; ++i) {  // 0 is the background
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < minArea) continue;
    const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                       stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    out.push_back({box, area, float(area) / float(box.area())});
  }
  std::sort(out.begin(), out.end(), [](const SkinRegion& a, const SkinRegion& b) { return a.area > b.area; });
  return out;
}

}  // namespace fc
