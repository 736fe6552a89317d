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
                                     const cv::Rect& roi, double highPassSigmaPx) {
  TrackingPyramid pyr;
  const int nLevels = std::max(1, levels);
  const int top = 1 << (nLevels - 1);
  // The region: roi grown by 8 px of the coarsest level, its corner on that level's grid so
  // that every level's pixel i of the region is the frame pyramid's pixel origin + i.
  const cv::Rect image(0, 0, frame.cols, frame.rows);
  const int margin = 8 * top;
  const int x0 = std::max(0, (roi.x - margin) / top * top), y0 = std::max(0, (roi.y - margin) / top * top);
  const cv::Rect region =
      cv::Rect(cv::Point(x0, y0), cv::Point(roi.x + roi.width + margin, roi.y + roi.height + margin)) & image;
  std::vector<cv::Mat> images;
  if (roi.area() > 0 && region.area() > 0) {
    cv::Mat g32;
    toGray8(frame(region)).convertTo(g32, CV_32F);
    cv::buildPyramid(g32, images, nLevels - 1);
  }
  pyr.levels.resize(size_t(nLevels));
  for (size_t l = 0; l < pyr.levels.size(); ++l) {
    PyramidLevel& lv = pyr.levels[l];
    // pyrDown centres destination pixel i on source pixel 2i, so intrinsics scale by 1/2.
    const double s = 1.0 / double(1 << l);
    lv.camera = cam;
    lv.camera.fx *= s;
    lv.camera.fy *= s;
    lv.camera.cx *= s;
    lv.camera.cy *= s;
    // The frame's level size, as buildPyramid would have made it.
    int w = frame.cols, h = frame.rows;
    for (size_t k = 0; k < l; ++k) w = (w + 1) / 2, h = (h + 1) / 2;
    lv.camera.width = w;
    lv.camera.height = h;
    if (l >= images.size()) continue;
    lv.gray = images[l];
    if (const double sigma = highPassSigmaPx * s; sigma >= 0.5) {
      cv::Mat low;
      cv::GaussianBlur(lv.gray, low, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
      lv.gray = lv.gray - low + 128.0;
    }
    lv.origin = cv::Point(x0 >> l, y0 >> l);
    cv::Rect r(int(roi.x * s) - 2, int(roi.y * s) - 2, int(roi.width * s) + 5, int(roi.height * s) + 5);
    // Sobel reads one pixel around: inside the region, except where the region is the
    // frame's own border (there Sobel reflects, as it did on the whole frame).
    cv::Rect inner = lv.region();
    if (inner.x > 0) inner.x += 1, inner.width -= 1;
    if (inner.y > 0) inner.y += 1, inner.height -= 1;
    if (inner.x + inner.width < w) inner.width -= 1;
    if (inner.y + inner.height < h) inner.height -= 1;
    r &= inner & cv::Rect(0, 0, w, h);
    lv.gradRoi = r;
    if (r.area() > 0) {
      // Sobel on a sub-matrix reads the neighbouring pixels at the ROI border, so the
      // gradients are the full-image ones. Scale 1/8 = per-pixel units.
      const cv::Rect local = r - lv.origin;
      cv::Sobel(lv.gray(local), lv.gx, CV_32F, 1, 0, 3, 1.0 / 8);
      cv::Sobel(lv.gray(local), lv.gy, CV_32F, 0, 1, 3, 1.0 / 8);
    }
  }
  return pyr;
}

}  // namespace fc
