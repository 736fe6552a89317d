#include "core/detect/skin_pca_face_detector.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/detect/image_utils.h"

namespace fc {

SkinPcaFaceDetector::SkinPcaFaceDetector(SkinModel skin, AverageFace face)
    : skin_(std::move(skin)), face_(std::move(face)) {}

SkinPcaFaceDetector SkinPcaFaceDetector::fromResources() {
  return SkinPcaFaceDetector(SkinModel::load(detectResourceDir() / "skin_model.yml"),
                             AverageFace::load(detectResourceDir() / "average_face.yml"));
}

std::vector<FaceCandidate> SkinPcaFaceDetector::detect(const cv::Mat& image) {
  const cv::Mat full = detail::toBgr(image);
  const double scale = std::min(1.0, double(workingSize) / std::max(full.cols, full.rows));
  cv::Mat bgr;
  if (scale < 1.0)
    cv::resize(full, bgr, cv::Size(), scale, scale, cv::INTER_AREA);
  else
    bgr = full;
  cv::Mat grey = detail::toGrey(bgr);

  const cv::Mat mask = skinMask(bgr, skin_, regionOptions);
  cv::Mat skinIntegral;
  cv::integral(mask / 255, skinIntegral, CV_32S);
  auto skinFraction = [&](const cv::Rect& r) {
    const int s = skinIntegral.at<int>(r.y + r.height, r.x + r.width) - skinIntegral.at<int>(r.y, r.x + r.width) -
                  skinIntegral.at<int>(r.y + r.height, r.x) + skinIntegral.at<int>(r.y, r.x);
    return float(s) / float(r.area());
  };

  struct Hit {
    cv::Rect box;
    double error;
  };
  std::vector<Hit> hits;
  const auto regions = findSkinRegions(bgr, skin_, regionOptions);
  const cv::Rect imageRect(0, 0, bgr.cols, bgr.rows);
  for (int ri = 0; ri < std::min<int>(maxRegions, int(regions.size())); ++ri) {
    const cv::Rect& reg = regions[ri].box;
    // A face box (brows to chin) is about as wide as the face's skin blob; the blob may also
    // hold the neck or a hand, so sizes from half to a little over the blob width are tried.
    const int side = std::max(reg.width, std::min(reg.height, reg.width * 3 / 2));
    for (double s = 0.45 * side; s <= 1.15 * side; s *= 1.12) {
      const int w = int(std::lround(s));
      if (w < 16) continue;
      const int stride = std::max(1, w / 8);
      for (int y = reg.y - w / 4; y + w <= reg.y + reg.height + w / 4; y += stride)
        for (int x = reg.x - w / 4; x + w <= reg.x + reg.width + w / 4; x += stride) {
          const cv::Rect r(x, y, w, w);
          if ((r & imageRect) != r) continue;
          // A face window is mostly skin (eyes, brows and mouth are the rest).
          if (skinFraction(r) < 0.45f) continue;
          const double e = face_.windowError(grey(r));
          if (e < face_.rejectThreshold) hits.push_back({r, e});
        }
    }
  }
  // Non-maximum suppression: the best window wins its neighbourhood.
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.error < b.error; });
  std::vector<FaceCandidate> out;
  std::vector<cv::Rect2f> kept;
  for (const auto& h : hits) {
    const cv::Rect2f b(h.box);
    bool suppressed = false;
    for (const auto& k : kept)
      if (detail::intersectionOverUnion(b, k) > 0.2f || (b & k).area() > 0.6f * std::min(b.area(), k.area()))
        suppressed = true;
    if (suppressed) continue;
    kept.push_back(b);
    const cv::Rect2f fullBox(b.x / scale, b.y / scale, b.width / scale, b.height / scale);
    out.push_back({fullBox, float(std::clamp(1.0 - h.error / (2 * face_.rejectThreshold), 0.0, 1.0)), {}});
  }
  return out;
}

}  // namespace fc
