#include "core/clone/stabilised_face.h"

#include "core/features/feature_points.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fc {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// z-buffered rasterisation of the placed prior into the stabilised grid: each covered pixel
// gets the camera-frame point of the nearest triangle (barycentric interpolation in screen
// space: the triangles are 2–6 px, where the perspective error is far below a pixel).
// Hand-written because OpenCV has no z-buffer and VTK is not allowed in core/.
int rasterisePrior(const Positions& camVerts, const Triangles& tris, const PinholeCamera& cam, const cv::Point2d& origin,
                   double scale, cv::Mat& camPts, cv::Mat& depth, bool depthOnly = false) {
  depth.create(camPts.size(), CV_32F);
  depth.setTo(cv::Scalar(std::numeric_limits<float>::infinity()));
  std::vector<Eigen::Vector2d> q(size_t(camVerts.rows()));
  for (int i = 0; i < camVerts.rows(); ++i) {
    const Eigen::Vector2d p = cam.project(camVerts.row(i).transpose());
    q[size_t(i)] = {(p.x() - origin.x) * scale, (p.y() - origin.y) * scale};
  }
  int covered = 0;
  for (int t = 0; t < tris.rows(); ++t) {
    const int ia = tris(t, 0), ib = tris(t, 1), ic = tris(t, 2);
    const Eigen::Vector2d a = q[size_t(ia)], b = q[size_t(ib)], c = q[size_t(ic)];
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (std::abs(area) < 1e-12) continue;
    const int x0 = std::max(0, int(std::floor(std::min({a.x(), b.x(), c.x()}))));
    const int x1 = std::min(camPts.cols - 1, int(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(0, int(std::floor(std::min({a.y(), b.y(), c.y()}))));
    const int y1 = std::min(camPts.rows - 1, int(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d p(x, y);
        const double wb = ((p - a).x() * (c - a).y() - (p - a).y() * (c - a).x()) / area;
        const double wc = ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / area;
        const double wa = 1 - wb - wc;
        if (wa < -1e-9 || wb < -1e-9 || wc < -1e-9) continue;
        const Eigen::RowVector3d X = wa * camVerts.row(ia) + wb * camVerts.row(ib) + wc * camVerts.row(ic);
        float& d = depth.at<float>(y, x);
        if (X.z() >= d) continue;
        if (!std::isfinite(d)) ++covered;
        d = float(X.z());
        if (!depthOnly) camPts.at<cv::Vec3f>(y, x) = cv::Vec3f(float(X.x()), float(X.y()), float(X.z()));
      }
  }
  return covered;
}

}  // namespace

StabilisedFace::StabilisedFace(const CylinderModel& cylinder, const HeadPose& neutralPose, const PinholeCamera& camera,
                               const cv::Rect2d& box, const std::vector<cv::Point2f>& neutralPoints,
                               const FaceShapePrior* prior, const StabilisedFaceOptions& opt,
                               const CylinderModel* trackerModel)
    : cam_(camera) {
  const double mx = box.width * opt.margin, my = box.height * opt.margin;
  origin_ = {box.x - mx, box.y - my};
  const double w = box.width + 2 * mx, h = box.height + 2 * my;
  scale_ = double(std::max(16, opt.width)) / w;
  if (opt.iodPx > 0 && neutralPoints.size() > size_t(std::max(kRightEyeOuter, kLeftEyeOuter))) {
    const double iod = cv::norm(neutralPoints[size_t(kRightEyeOuter)] - neutralPoints[size_t(kLeftEyeOuter)]);
    // Bounded to half / twice the width rule's frame: eye corners found far too close or too
    // far apart for the box (a bad start) must not make a frame of a few or a million pixels.
    if (std::isfinite(iod) && iod > 1) scale_ = std::clamp(opt.iodPx / iod, 0.5 * scale_, 2.0 * scale_);
  }
  size_ = cv::Size(std::max(16, int(std::lround(w * scale_))), std::max(16, int(std::lround(h * scale_))));

  // Camera-frame points at the neutral frame: prior first, cylinder where the prior is absent.
  cv::Mat camPts(size_, CV_32FC3, cv::Scalar(kNaN, kNaN, kNaN));
  if (prior && opt.useShapePrior && prior->vertices.rows() > 0) {
    const Eigen::Vector3d front = neutralPose.apply(Eigen::Vector3d(0, 0, -cylinder.radius));
    const PlacedPrior placed = placePrior(*prior, neutralPoints, camera, front.z());
    priorRmsPx_ = placed.rmsPx;
    cv::Mat depth;
    priorPixels_ = rasterisePrior(placed.cameraVertices, prior->triangles, camera, origin_, scale_, camPts, depth);
    // Kept for the visibility test of later frames, in the head frame.
    priorHead_ = (placed.cameraVertices.rowwise() - neutralPose.translation.transpose()) * neutralPose.R();
    priorTris_ = prior->triangles;
  }
  head_.create(size_, CV_32FC3);
  const Eigen::Matrix3d Rt = neutralPose.R().transpose();
  // The surface off the prior (surfaceWidth): a cylinder of radius k·r about an axis moved
  // back by (k − 1)·r, so its front stays at z = −r; cast in its own frame, then moved.
  CylinderModel wide = cylinder;
  HeadPose widePose = neutralPose;
  Eigen::Vector3d wideOffset = Eigen::Vector3d::Zero();
  if (opt.surfaceWidth > 1 && !cylinder.relief && cylinder.verticalSemiAxis <= 0) {
    wide.radius = cylinder.radius * opt.surfaceWidth;
    wideOffset = Eigen::Vector3d(0, 0, wide.radius - cylinder.radius);
    widePose.translation = neutralPose.translation + neutralPose.R() * wideOffset;
  }
  int noSurfaceRows = size_.height;
  if (opt.noSurfaceAboveEyesOnly && neutralPoints.size() > size_t(std::max(kRightEyeOuter, kLeftEyeOuter))) {
    const cv::Point2f r = neutralPoints[size_t(kRightEyeOuter)], l = neutralPoints[size_t(kLeftEyeOuter)];
    if (std::isfinite(r.y) && std::isfinite(l.y))
      noSurfaceRows = int(std::min(toStabilised(r).y, toStabilised(l).y));
  }
  for (int y = 0; y < size_.height; ++y)
    for (int x = 0; x < size_.width; ++x) {
      const cv::Vec3f c = camPts.at<cv::Vec3f>(y, x);
      std::optional<Eigen::Vector3d> X;
      if (std::isfinite(c[0])) {
        X = Rt * (Eigen::Vector3d(c[0], c[1], c[2]) - neutralPose.translation);
      } else {
        const cv::Point2f u = toNeutralImage(cv::Point2f(float(x), float(y)));
        X = wide.rayHit(widePose, camera, u.x, u.y);
        if (X) *X += wideOffset;
      }
      if (X) {
        head_.at<cv::Vec3f>(y, x) = cv::Vec3f(float(X->x()), float(X->y()), float(X->z()));
        validIdx_.push_back(y * size_.width + x);
        validPts_.emplace_back(X->cast<float>());
        onPrior_.push_back(std::isfinite(c[0]));
      } else {
        head_.at<cv::Vec3f>(y, x) = cv::Vec3f(kNaN, kNaN, kNaN);
        if (opt.noSurfaceFromNeutral && y < noSurfaceRows) noSurfaceIdx_.push_back(y * size_.width + x);
      }
    }

  if (opt.extendBorder && !validIdx_.empty() && validIdx_.size() < size_t(size_.area())) {
    // The nearest surface pixel of every other pixel: OpenCV's distance transform labels each
    // pixel with its nearest zero pixel (here: the surface's).
    cv::Mat off(size_, CV_8U, cv::Scalar(255)), dist, labels;
    for (int k : validIdx_) off.ptr<uchar>()[k] = 0;
    cv::distanceTransform(off, dist, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
    std::vector<int> pixelOfLabel(size_t(size_.area()) + 1, -1);
    for (int k : validIdx_) pixelOfLabel[size_t(labels.ptr<int>()[k])] = k;
    for (int k = 0; k < size_.area(); ++k)
      if (off.ptr<uchar>()[k] && dist.ptr<float>()[k] <= opt.extendBorderPx) {
        const int src = pixelOfLabel[size_t(labels.ptr<int>()[k])];
        if (src >= 0) borderFill_.emplace_back(k, src);
      }
  }

  // Pairs for the motion transfer: prior points inside the face box (where the tracker's
  // template and the features are) with the cylinder point behind the same neutral pixel,
  // on a grid 20 points across (≈ 400 pairs; 10 or 40 across measured the same).
  if (priorPixels_ > 0) {
    std::vector<Eigen::Vector3d> model, face;
    const cv::Rect inner(cv::Point(int(std::ceil(mx * scale_)), int(std::ceil(my * scale_))),
                         cv::Point(int((mx + box.width) * scale_), int((my + box.height) * scale_)));
    const int step = std::max(1, inner.width / 20);
    for (int y = inner.y; y < inner.y + inner.height; y += step)
      for (int x = inner.x; x < inner.x + inner.width; x += step) {
        if (x >= size_.width || y >= size_.height || !std::isfinite(camPts.at<cv::Vec3f>(y, x)[0])) continue;
        const cv::Point2f u = toNeutralImage(cv::Point2f(float(x), float(y)));
        const auto C = (trackerModel ? *trackerModel : cylinder).rayHit(neutralPose, camera, u.x, u.y);
        if (!C) continue;
        const cv::Vec3f h = head_.at<cv::Vec3f>(y, x);
        model.push_back(*C);
        face.emplace_back(h[0], h[1], h[2]);
      }
    transfer_ = ModelMotionTransfer(std::move(model), std::move(face), camera);
  }
}

cv::Mat StabilisedFace::surfaceMask() const {
  cv::Mat m(size_, CV_8U, cv::Scalar(0));
  for (int k : validIdx_) m.ptr<uchar>()[k] = 255;
  return m;
}

cv::Point2f StabilisedFace::toStabilised(const cv::Point2f& p) const {
  return {float((p.x - origin_.x) * scale_), float((p.y - origin_.y) * scale_)};
}

cv::Point2f StabilisedFace::toNeutralImage(const cv::Point2f& s) const {
  return {float(s.x / scale_ + origin_.x), float(s.y / scale_ + origin_.y)};
}

std::optional<Eigen::Vector3d> StabilisedFace::headPoint(const cv::Point2f& s) const {
  const int x0 = int(std::floor(s.x)), y0 = int(std::floor(s.y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= size_.width || y0 + 1 >= size_.height) return std::nullopt;
  const float fx = s.x - float(x0), fy = s.y - float(y0);
  cv::Vec3f acc(0, 0, 0);
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx) {
      const cv::Vec3f v = head_.at<cv::Vec3f>(y0 + dy, x0 + dx);
      if (!std::isfinite(v[0])) return std::nullopt;
      acc += v * ((dx ? fx : 1 - fx) * (dy ? fy : 1 - fy));
    }
  return Eigen::Vector3d(acc[0], acc[1], acc[2]);
}

cv::Point2f StabilisedFace::imagePoint(const Eigen::Vector3d& X, const HeadPose& pose) const {
  const Eigen::Vector2d p = cam_.project(pose.apply(X));
  return {float(p.x()), float(p.y())};
}

void StabilisedFace::warp(const cv::Mat& grey, const HeadPose& pose, cv::Mat& out, const cv::Mat* fill,
                          const cv::Mat* margin) const {
  mapX_.create(size_, CV_32F);
  mapY_.create(size_, CV_32F);
  // Pixels off the face map to −2, not −1: OpenCV's bilinear remap writes the border value
  // at once only for a source pixel whose whole 2×2 cell is outside; at −1 the cell touches
  // column 0 and each such pixel goes through borderInterpolate (3.6 % of the pipeline's CPU
  // in a profile). The value written is 0 either way.
  mapX_.setTo(-2);
  mapY_.setTo(-2);
  const Eigen::Matrix3f R = pose.R().cast<float>();
  const Eigen::Vector3f t = pose.translation.cast<float>();
  const float fx = float(cam_.fx), fy = float(cam_.fy), cx = float(cam_.cx), cy = float(cam_.cy);
  float* mx = mapX_.ptr<float>();
  float* my = mapY_.ptr<float>();
  for (size_t i = 0; i < validIdx_.size(); ++i) {
    const Eigen::Vector3f c = R * validPts_[i] + t;
    if (c.z() <= 1.0f) continue;
    mx[validIdx_[i]] = fx * c.x() / c.z() + cx;
    my[validIdx_[i]] = fy * c.y() / c.z() + cy;
  }
  // Without a margin image (the neutral frame's own warp), the pixels without a surface take
  // the camera frame's pixel at their neutral image position.
  if (!margin)
    for (int k : noSurfaceIdx_) {
      const cv::Point2f u = toNeutralImage(cv::Point2f(float(k % size_.width), float(k / size_.width)));
      mx[k] = u.x;
      my[k] = u.y;
    }
  for (const auto& [k, src] : borderFill_) {
    mx[k] = mx[src];
    my[k] = my[src];
  }
  cv::remap(grey, out, mapX_, mapY_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  if (margin && !noSurfaceIdx_.empty() && margin->size() == size_ && margin->type() == out.type()) {
    uchar* po = out.ptr<uchar>();
    const uchar* pm = margin->ptr<uchar>();
    for (int k : noSurfaceIdx_) po[k] = pm[k];
  }
  if (!fill || priorHead_.rows() == 0 || fill->size() != size_ || fill->type() != out.type()) return;

  // Visibility: the face prior is z-buffered at this pose over the face's image region; a
  // surface point more than kOcclusionMm behind the nearest surface on its ray is hidden
  // (the far flank of the nose at 30° of yaw) and takes the neutral template's value, so LK
  // sees "no change" there instead of the nose's edge sliding over the cheek.
  constexpr float kOcclusionMm = 3.0f;
  const Positions camV = (priorHead_ * pose.R().transpose()).rowwise() + pose.translation.transpose();
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (int i = 0; i < camV.rows(); ++i) {
    const Eigen::Vector2d q = cam_.project(camV.row(i).transpose());
    x0 = std::min(x0, q.x()); y0 = std::min(y0, q.y()); x1 = std::max(x1, q.x()); y1 = std::max(y1, q.y());
  }
  const cv::Point2d o(std::floor(x0) - 1, std::floor(y0) - 1);
  const cv::Size zs(int(x1 - o.x) + 3, int(y1 - o.y) + 3);
  if (zs.width <= 0 || zs.height <= 0 || zs.area() > 4 * cam_.width * cam_.height) return;
  zScratch_.create(zs, CV_32FC3);
  rasterisePrior(camV, priorTris_, cam_, o, 1.0, zScratch_, zBuffer_, true);
  uchar* po = out.ptr<uchar>();
  const uchar* pf = fill->ptr<uchar>();
  for (size_t i = 0; i < validIdx_.size(); ++i) {
    if (!onPrior_[i]) continue;
    const int k = validIdx_[i];
    const float u = mx[k], v = my[k];
    if (u < 0) continue;
    const int zx = int(std::lround(u - o.x)), zy = int(std::lround(v - o.y));
    if (zx < 0 || zy < 0 || zx >= zs.width || zy >= zs.height) continue;
    const float z = (R * validPts_[i] + t).z();
    if (z > zBuffer_.at<float>(zy, zx) + kOcclusionMm) po[k] = pf[k];
  }
}

}  // namespace fc
