#include "core/detect/lip_colour.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/detect/face_frame.h"

namespace fc {

LipColourResult refineMouthByLipColour(const cv::Mat& bgr, std::vector<cv::Point2f>& p) {
  LipColourResult r;
  if (bgr.channels() != 3 || bgr.depth() != CV_8U) return r;
  const FaceFrame f = FaceFrame::fromFeaturePoints(p);
  const cv::Point2d cr = f.toUnits(p[8]), up = f.toUnits(p[9]), cl = f.toUnits(p[10]), lo = f.toUnits(p[11]);
  const cv::Point2d centre = (cr + cl + up + lo) * 0.25;
  const double width = cl.x - cr.x;
  if (width <= 0.1) return r;
  // The search box, face units: wide enough for a mouth 1.5× the current one, tall enough
  // for an open laugh, not so tall that the nostrils or the chin's shadow come in.
  const cv::Point2d tl = unitsToCrop({centre.x - 0.75 * width, centre.y - 0.3});
  const cv::Point2d br = unitsToCrop({centre.x + 0.75 * width, centre.y + 0.4});
  const cv::Mat crop = canonicalCrop(bgr, f);
  const cv::Rect roi = cv::Rect(cv::Point(int(tl.x), int(tl.y)), cv::Point(int(br.x), int(br.y))) &
                       cv::Rect(0, 0, crop.cols, crop.rows);
  if (roi.width < 16 || roi.height < 12) return r;
  // Pseudo-hue R/(R+G): independent of brightness, high on lips, lower on skin.
  std::vector<cv::Mat> ch;
  cv::split(crop(roi), ch);
  cv::Mat rr, gg, hue;
  ch[2].convertTo(rr, CV_32F);
  ch[1].convertTo(gg, CV_32F);
  cv::divide(rr, rr + gg + 1.f, hue);
  cv::Mat hue8;
  cv::normalize(hue, hue8, 0, 255, cv::NORM_MINMAX, CV_8U);
  cv::GaussianBlur(hue8, hue8, cv::Size(5, 5), 0);
  cv::Mat mask;
  cv::threshold(hue8, mask, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  // Join the two lips across the teeth or the lip line (a taller than wide kernel).
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 11)));
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3)));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids);
  // The blob under the current mouth centre, else the largest one crossing its column.
  const cv::Point c0(int(unitsToCrop(centre).x) - roi.x, int(unitsToCrop(centre).y) - roi.y);
  int best = -1, bestArea = 0;
  for (int i = 1; i < n; ++i) {
    const int x0 = stats.at<int>(i, cv::CC_STAT_LEFT), w = stats.at<int>(i, cv::CC_STAT_WIDTH);
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (x0 > c0.x || x0 + w <= c0.x) continue;
    if (area > bestArea) best = i, bestArea = area;
  }
  if (best < 0) return r;
  const int x0 = stats.at<int>(best, cv::CC_STAT_LEFT), w = stats.at<int>(best, cv::CC_STAT_WIDTH);
  const int y0 = stats.at<int>(best, cv::CC_STAT_TOP), h = stats.at<int>(best, cv::CC_STAT_HEIGHT);
  // A blob touching the box's sides is skin or shadow leaking in, not lips.
  if (x0 <= 0 || x0 + w >= roi.width || h < 4) return r;
  const double foundWidth = w / kCropScale;
  r.widthRatio = foundWidth / width;
  if (r.widthRatio < 0.6 || r.widthRatio > 1.45) return r;
  // Corners: the mean row of the blob's outermost columns; lip points: the blob's top and
  // bottom in the middle column.
  auto meanRow = [&](int col) {
    double s = 0;
    int k = 0;
    for (int y = y0; y < y0 + h; ++y)
      if (labels.at<int>(y, col) == best) s += y, ++k;
    return k ? s / k : NAN;
  };
  const int mid = x0 + w / 2;
  int top = -1, bottom = -1;
  for (int y = y0; y < y0 + h; ++y)
    if (labels.at<int>(y, mid) == best) {
      if (top < 0) top = y;
      bottom = y;
    }
  if (top < 0) return r;
  const double yr = meanRow(x0), yl = meanRow(x0 + w - 1);
  auto toImage = [&](double cx, double cy) { return f.toImage(cropToUnits({cx + roi.x, cy + roi.y})); };
  // Half way between the colour evidence and where the points were (keypoint + template):
  // on dlib's training faces that was neutral over all faces (12.5 %) and the best on the
  // frontal ones (10.7 → 10.2 %); taking the colour points alone did 12.8 / 10.0 %.
  const cv::Point2f found[4] = {toImage(x0, yr), toImage(mid, top), toImage(x0 + w - 1, yl), toImage(mid, bottom)};
  for (int i = 0; i < 4; ++i) p[8 + i] = (p[8 + i] + found[i]) * 0.5f;
  r.found = true;
  return r;
}

}  // namespace fc
