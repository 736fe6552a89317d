#include "core/track/tracking_pyramid.h"

#include <opencv2/imgproc.hpp>

namespace fc {

cv::Mat toGray8(const cv::Mat& frame) {
  if (frame.channels() == 1) return frame;
  cv::Mat g;
  cv::cvtColor(frame, g, frame.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  return g;
}

TrackingPyramid buildTrackingPyramid(const cv::Mat& frame, const PinholeCamera& cam, int levels,
                                     const cv::Rect& roi) {
  TrackingPyramid pyr;
  cv::Mat g32;
  toGray8(frame).convertTo(g32, CV_32F);
  std::vector<cv::Mat> images;
  cv::buildPyramid(g32, images, std::max(0, levels - 1));
  pyr.levels.resize(images.size());
  for (size_t l = 0; l < images.size(); ++l) {
    PyramidLevel& lv = pyr.levels[l];
    lv.gray = images[l];
    // pyrDown centres destination pixel i on source pixel 2i, so intrinsics scale by 1/2.
    const double s = 1.0 / double(1 << l);
    lv.camera = cam;
    lv.camera.fx *= s;
    lv.camera.fy *= s;
    lv.camera.cx *= s;
    lv.camera.cy *= s;
    lv.camera.width = lv.gray.cols;
    lv.camera.height = lv.gray.rows;
    cv::Rect r(int(roi.x * s) - 2, int(roi.y * s) - 2, int(roi.width * s) + 5, int(roi.height * s) + 5);
    r &= cv::Rect(0, 0, lv.gray.cols, lv.gray.rows);
    lv.gradRoi = r;
    if (r.area() > 0) {
      // Sobel on a sub-matrix reads the neighbouring pixels of the full image at the ROI
      // border, so the gradients are the full-image ones. Scale 1/8 = per-pixel units.
      cv::Sobel(lv.gray(r), lv.gx, CV_32F, 1, 0, 3, 1.0 / 8);
      cv::Sobel(lv.gray(r), lv.gy, CV_32F, 0, 1, 3, 1.0 / 8);
    }
  }
  return pyr;
}

}  // namespace fc
