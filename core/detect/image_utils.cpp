#include "core/detect/image_utils.h"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace fc::detail {

static void checkInput(const cv::Mat& image) {
  if (image.empty()) throw std::invalid_argument("face detection: empty image");
  if (image.depth() != CV_8U) throw std::invalid_argument("face detection: expected an 8-bit image");
  const int c = image.channels();
  if (c != 1 && c != 3 && c != 4) throw std::invalid_argument("face detection: expected 1, 3 or 4 channels");
}

cv::Mat toGrey(const cv::Mat& image) {
  checkInput(image);
  if (image.channels() == 1) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, image.channels() == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  return grey;
}

cv::Mat toBgr(const cv::Mat& image) {
  checkInput(image);
  if (image.channels() == 3) return image;
  cv::Mat bgr;
  cv::cvtColor(image, bgr, image.channels() == 1 ? cv::COLOR_GRAY2BGR : cv::COLOR_BGRA2BGR);
  return bgr;
}

float intersectionOverUnion(const cv::Rect2f& a, const cv::Rect2f& b) {
  const float inter = (a & b).area();
  const float uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0.f;
}

}  // namespace fc::detail
