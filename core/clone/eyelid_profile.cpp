#include "core/clone/eyelid_profile.h"

#include "core/features/feature_points.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace fc {
namespace {

bool present(const cv::Point2f& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// extendedFeaturePoints(): upper lids 12 (right), 13 (left); lower lids 14, 15; eye corners
// 4, 5 (right outer, inner) and 6, 7 (left inner, outer).
constexpr int kUpper[2] = {kMajorFeatureCount, kMajorFeatureCount + 1};
constexpr int kLower[2] = {kMajorFeatureCount + 2, kMajorFeatureCount + 3};
constexpr int kOuter[2] = {kRightEyeOuter, kLeftEyeOuter};
constexpr int kInner[2] = {kRightEyeOuter + 1, kLeftEyeOuter - 1};

}  // namespace

void EyelidProfile::reset(const cv::Mat& neutral, const std::vector<cv::Point2f>& pts) {
  neutralPoints_ = pts;
  for (int k = 0; k < 2; ++k) {
    Eye& e = eyes_[size_t(k)];
    e = Eye{};
    e.upper = kUpper[k];
    e.lower = kLower[k];
    e.outer = kOuter[k];
    e.inner = kInner[k];
    if (!opt_.enabled || int(pts.size()) <= e.lower) continue;
    const cv::Point2f u = pts[size_t(e.upper)], l = pts[size_t(e.lower)];
    if (!present(u) || !present(l) || !(l.y > u.y)) continue;
    e.x = 0.5 * (u.x + l.x);
    e.upperY = u.y;
    e.lowerY = l.y;
    std::vector<float> p;
    double y0 = 0;
    if (!profile(neutral, e, 0, p, y0)) continue;
    const double mid = 0.5 * (e.upperY + e.lowerY);
    e.upperEdge = edge(p, y0, e.upperY - opt_.marginPx, mid, -1);
    e.lowerEdge = edge(p, y0, mid, e.lowerY + opt_.marginPx, +1);
    e.usable = e.upperEdge.found && e.lowerEdge.found && e.upperEdge.strength >= opt_.minContrast &&
               e.lowerEdge.strength >= opt_.minContrast && e.lowerEdge.row > e.upperEdge.row;
    if (e.usable)
      e.openingMeasured = meanOver(p, y0, y0, e.upperEdge.row - 1, e.skin) &&
                          meanOver(p, y0, e.upperEdge.row + 1, e.lowerEdge.row - 1, e.opening) && e.skin > e.opening;
  }
}

bool EyelidProfile::profile(const cv::Mat& grey, const Eye& eye, double columnShiftPx, std::vector<float>& out,
                            double& firstRow) const {
  // One row more at each end than searched, for the central differences.
  const double top = eye.upperY - opt_.marginPx - 1, bottom = eye.lowerY + opt_.marginPx + 1;
  const int rows = std::max(3, int(std::ceil(bottom - top)) + 1);
  const int cols = 2 * std::max(0, opt_.halfWidthPx) + 1;
  firstRow = top;
  const cv::Point2f centre(float(eye.x + columnShiftPx), float(firstRow + 0.5 * (rows - 1)));
  if (centre.x - cols < 0 || centre.x + cols >= grey.cols || firstRow < 0 || firstRow + rows >= grey.rows) return false;
  // Bilinear strip, columns averaged into one profile (OpenCV does both).
  cv::Mat strip, prof;
  cv::getRectSubPix(grey, cv::Size(cols, rows), centre, strip, CV_32F);
  cv::reduce(strip, prof, 1, cv::REDUCE_AVG);
  out.assign(prof.ptr<float>(), prof.ptr<float>() + rows);
  return true;
}

bool EyelidProfile::meanOver(const std::vector<float>& p, double y0, double from, double to, double& mean) {
  const int i0 = std::max(0, int(std::ceil(from - y0))), i1 = std::min(int(p.size()) - 1, int(std::floor(to - y0)));
  if (i1 < i0) return false;
  double sum = 0;
  for (int i = i0; i <= i1; ++i) sum += p[size_t(i)];
  mean = sum / double(i1 - i0 + 1);
  return true;
}

EyelidProfile::Edge EyelidProfile::edge(const std::vector<float>& p, double y0, double from, double to, int sign) {
  // Central differences, signed so the wanted edge is positive; the strongest sample in
  // [from, to], refined by a parabola through it and its neighbours.
  Edge best;
  const int n = int(p.size());
  const int i0 = std::max(1, int(std::ceil(from - y0))), i1 = std::min(n - 2, int(std::floor(to - y0)));
  auto g = [&](int i) { return sign * 0.5 * (double(p[size_t(i + 1)]) - double(p[size_t(i - 1)])); };
  int at = -1;
  for (int i = i0; i <= i1; ++i)
    if (at < 0 || g(i) > best.strength) {
      best.strength = g(i);
      at = i;
    }
  if (at < 0) return best;
  double sub = 0;
  if (at - 1 >= 1 && at + 1 <= n - 2) {
    const double a = g(at - 1), b = g(at), c = g(at + 1), den = a - 2 * b + c;
    if (den < 0) sub = std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
  }
  best.row = y0 + at + sub;
  best.found = true;
  return best;
}

EyelidProfile::Reading EyelidProfile::read(const cv::Mat& grey, int k, double columnShiftPx) const {
  Reading r;
  const Eye& e = eyes_[size_t(k)];
  if (!e.usable) return r;
  std::vector<float> p;
  double y0 = 0;
  if (!profile(grey, e, columnShiftPx, p, y0)) return r;  // the strip is off the image
  // The lower lid's edge first (it moves little), then the upper's above it.
  const double gap = e.lowerEdge.row - e.upperEdge.row;
  const Edge lo = edge(p, y0, e.lowerEdge.row - 0.5 * gap, e.lowerY + opt_.marginPx, +1);
  const double loShare = lo.found ? lo.strength / e.lowerEdge.strength : 0;
  const double lower = loShare >= opt_.shutShare ? lo.row : e.lowerEdge.row;
  const Edge up = edge(p, y0, e.upperY - opt_.marginPx, lower - 1, -1);
  // The upper step's fading is judged against the lower's: a turned head's far eye is
  // foreshortened and shaded, which weakens both steps alike, while a shutting eye loses the
  // upper one only (at yaw 30° the far eye was read shut: 2.3 % IOD false δv in those frames).
  // With the lower step all but gone too (under half the shut share) there is nothing to judge
  // against: the upper's own fading decides.
  const double upShare = up.found ? up.strength / e.upperEdge.strength : 0;
  const double against = loShare >= 0.5 * opt_.shutShare ? std::min(loShare, 1.0) : 1.0;
  const bool open = up.found && upShare >= opt_.shutShare * against;
  r.valid = true;
  r.lowerShiftPx = lower - e.lowerEdge.row;
  r.upperShiftPx = (open ? up.row : lower) - e.upperEdge.row;  // shut: the upper lid on the lower
  // A faded upper step, read by the dark band instead (EyelidOptions::darkBandWhenFaded): the
  // share of the neutral opening still as dark as at neutral, above shutDarkShare, is the share
  // the lid left open.
  double opening = 0;
  if (!open && opt_.darkBandWhenFaded && e.openingMeasured &&
      meanOver(p, y0, e.upperEdge.row + 1, e.lowerEdge.row - 1, opening)) {
    const double share = (e.skin - opening) / (e.skin - e.opening);
    const double dark = std::clamp((share - opt_.shutDarkShare) / std::max(1e-6, 1 - opt_.shutDarkShare), 0.0, 1.0);
    r.upperShiftPx = lower - dark * (e.lowerEdge.row - e.upperEdge.row) - e.upperEdge.row;
  }
  return r;
}

void EyelidProfile::measure(const cv::Mat& grey, std::vector<TrackedPoint>& points) const {
  for (int k = 0; k < 2; ++k) {
    const Eye& e = eyes_[size_t(k)];
    if (!e.usable || int(points.size()) <= e.lower) continue;
    // The eye's rigid shift in the stabilised frame: its corners' mean displacement (LK's).
    cv::Point2f shift(0, 0);
    int n = 0;
    for (int c : {e.outer, e.inner})
      if (present(neutralPoints_[size_t(c)]) && points[size_t(c)].confidence >= 0.25f) {
        shift += points[size_t(c)].position - neutralPoints_[size_t(c)];
        ++n;
      }
    if (n > 0) shift *= 1.f / float(n);
    const Reading r = read(grey, k, shift.x);
    if (!r.valid) continue;
    for (const auto& [idx, dy] : {std::pair<int, double>{e.upper, r.upperShiftPx}, {e.lower, r.lowerShiftPx}}) {
      TrackedPoint& p = points[size_t(idx)];
      p.position = cv::Point2f(neutralPoints_[size_t(idx)].x + shift.x, neutralPoints_[size_t(idx)].y + float(dy));
      p.confidence = 1;
      p.fbErrorPx = 0;
      p.source = TrackedPoint::Source::Anchored;
    }
  }
}

}  // namespace fc
