#include "core/detect/cascade_face_detector.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/detect/image_utils.h"

namespace fc {

cv::CascadeClassifier loadOpenCvCascade(const std::filesystem::path& file) {
  const auto path = file.is_absolute() ? file : opencvDataDir() / file;
  if (!std::filesystem::is_regular_file(path))
    throw DetectError("cascade not found: " + path.string() + " (install opencv-data or set FC_OPENCV_DATA_DIR)");
  cv::CascadeClassifier c;
  if (!c.load(path.string())) throw DetectError("cascade does not load: " + path.string());
  return c;
}

CascadeFaceDetector::CascadeFaceDetector(const std::filesystem::path& cascadeFile)
    : cascade_(loadOpenCvCascade(cascadeFile.empty()
                                     ? std::filesystem::path("haarcascades/haarcascade_frontalface_alt2.xml")
                                     : cascadeFile)) {}

std::vector<FaceCandidate> CascadeFaceDetector::detect(const cv::Mat& image) {
  const cv::Mat grey = detail::toGrey(image);
  const cv::Size window = cascade_.getOriginalWindowSize();
  const double minFace = std::max(double(window.width), minFaceFraction * std::min(grey.cols, grey.rows));
  const double scale = std::min(1.0, 1.2 * window.width / minFace);
  cv::Mat small;
  if (scale < 1.0)
    cv::resize(grey, small, cv::Size(), scale, scale, cv::INTER_AREA);
  else
    small = grey;
  // Histogram equalisation: the cascade's features are contrast sensitive, and webcam
  // frames are often dim.
  cv::equalizeHist(small, small);
  const int minSide = int(std::lround(minFace * scale));
  std::vector<cv::Rect> rects;
  std::vector<int> neighbours;
  cascade_.detectMultiScale(small, rects, neighbours, scaleStep, 3, 0, cv::Size(minSide, minSide));
  std::vector<FaceCandidate> out;
  for (size_t i = 0; i < rects.size(); ++i) {
    // Neighbour count (how many overlapping windows agreed) is the cascade's own evidence;
    // squash it to [0, 1] so 3 neighbours (the acceptance minimum) scores ~0.45.
    const float score = 1.f - std::exp(-float(neighbours[i]) / 5.f);
    const cv::Rect& r = rects[i];
    out.push_back({cv::Rect2f(float(r.x / scale), float(r.y / scale), float(r.width / scale), float(r.height / scale)), score, {}});
  }
  std::sort(out.begin(), out.end(), [](const FaceCandidate& a, const FaceCandidate& b) {
    return a.score != b.score ? a.score > b.score : a.box.area() > b.box.area();
  });
  return out;
}

}  // namespace fc
