#include "core/track/feature_head_tracker.h"

#include "core/track/cylinder_template.h"
#include "core/track/tracking_pyramid.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>


#include <stdexcept>

namespace fc {
namespace {

cv::Matx33d cameraMatrix(const PinholeCamera& c) { return {c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1}; }

HeadPose poseFromRvecTvec(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  HeadPose p;
  const Eigen::Vector3d w(rvec[0], rvec[1], rvec[2]);
  const double a = w.norm();
  if (a > 1e-15) p.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(a, w / a));
  p.translation = {tvec[0], tvec[1], tvec[2]};
  return p;
}

void rvecTvecFromPose(const HeadPose& p, cv::Vec3d& rvec, cv::Vec3d& tvec) {
  const Eigen::AngleAxisd aa(p.rotation);
  const Eigen::Vector3d w = aa.axis() * aa.angle();
  rvec = {w.x(), w.y(), w.z()};
  tvec = {p.translation.x(), p.translation.y(), p.translation.z()};
}

}  // namespace

FeatureHeadTracker::FeatureHeadTracker(const PinholeCamera& camera, FeatureOptions options)
    : camera_(camera), opt_(std::move(options)) {}

void FeatureHeadTracker::seed(const cv::Mat& gray, int wanted) {
  if (wanted <= 0) return;
  const cv::Rect box = projectedFaceRect(cylinder_, pose_, camera_, 0);
  if (box.area() <= 0) return;
  cv::Mat mask = cv::Mat::zeros(gray.size(), CV_8U);
  cv::ellipse(mask, cv::RotatedRect(cv::Point2f(box.x + box.width / 2.f, box.y + box.height / 2.f),
                                    cv::Size2f(box.width * 0.85f, box.height * 0.9f), 0),
              cv::Scalar(255), cv::FILLED);
  for (const auto& p : points_) cv::circle(mask, p, int(opt_.minDistancePx), cv::Scalar(0), cv::FILLED);
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(gray, corners, wanted, 0.01, opt_.minDistancePx, mask);
  for (const auto& c : corners) {
    const auto hit = cylinder_.rayHit(pose_, camera_, c.x, c.y);
    if (!hit || cylinder_.facing(pose_, *hit) < opt_.minFacing) continue;
    points_.push_back(c);
    model_.emplace_back(float(hit->x()), float(hit->y()), float(hit->z()));
  }
}

TrackResult FeatureHeadTracker::initialise(const cv::Mat& frame, const cv::Rect& faceBox) {
  if (frame.empty() || faceBox.area() <= 0) throw std::invalid_argument("features: empty frame or face box");
  return initialise(frame, fitCylinderToFaceBox(faceBox, camera_, opt_.faceWidthMm, 0, opt_.boxWidthShare));
}

TrackResult FeatureHeadTracker::initialise(const cv::Mat& frame, const CylinderFit& fit) {
  if (frame.empty() || fit.cylinder.radius <= 0 || fit.pose.translation.z() <= fit.cylinder.radius)
    throw std::invalid_argument("features: empty frame or a cylinder not in front of the camera");
  cylinder_ = fit.cylinder;
  pose_ = fit.pose;
  prevGray_ = toGray8(frame).clone();
  points_.clear();
  model_.clear();
  seed(prevGray_, opt_.maxCorners);
  lost_ = int(points_.size()) < opt_.minInliers;
  initialised_ = true;
  TrackResult first;
  first.pose = pose_;
  first.status = lost_ ? TrackStatus::Lost : TrackStatus::Tracked;
  first.quality = lost_ ? 0 : 1;
  return first;
}

TrackResult FeatureHeadTracker::track(const cv::Mat& frame) {
  if (!initialised_) throw std::logic_error("features: track() before initialise()");
  const cv::Mat gray = toGray8(frame).clone();
  TrackResult out;
  const bool wasLost = lost_;
  if (lost_) {
    // Re-detection: a box re-seeds the model at that position with the last rotation.
    std::optional<cv::Rect> box = redetect_ ? redetect_(frame) : std::nullopt;
    if (!box) {
      prevGray_ = gray;
      out.pose = pose_;
      out.status = TrackStatus::Lost;
      return out;
    }
    const CylinderFit fit = fitCylinderToFaceBox(*box, camera_, opt_.faceWidthMm, 0, opt_.boxWidthShare);
    pose_.translation = fit.pose.translation;
    points_.clear();
    model_.clear();
    seed(gray, opt_.maxCorners);
    prevGray_ = gray;
    lost_ = int(points_.size()) < opt_.minInliers;
    out.pose = pose_;
    out.status = lost_ ? TrackStatus::Lost : TrackStatus::Recovered;
    return out;
  }

  std::vector<cv::Point2f> next, back;
  std::vector<uchar> st1, st2;
  std::vector<float> err;
  if (!points_.empty()) {
    cv::calcOpticalFlowPyrLK(prevGray_, gray, points_, next, st1, err);
    cv::calcOpticalFlowPyrLK(gray, prevGray_, next, back, st2, err);
  }
  std::vector<cv::Point2f> img;
  std::vector<cv::Point3f> obj;
  for (size_t i = 0; i < points_.size(); ++i) {
    if (!st1[i] || !st2[i]) continue;
    const cv::Point2f d = back[i] - points_[i];
    if (d.dot(d) > opt_.fbMaxErrorPx * opt_.fbMaxErrorPx) continue;
    img.push_back(next[i]);
    obj.push_back(model_[i]);
  }
  std::vector<int> inliers;
  cv::Vec3d rvec, tvec;
  rvecTvecFromPose(pose_, rvec, tvec);
  bool ok = int(img.size()) >= opt_.minInliers &&
            cv::solvePnPRansac(obj, img, cameraMatrix(camera_), cv::noArray(), rvec, tvec, true, 100,
                               float(opt_.ransacReprojPx), 0.99, inliers, cv::SOLVEPNP_ITERATIVE);
  ok = ok && int(inliers.size()) >= opt_.minInliers && tvec[2] > 0;
  prevGray_ = gray;
  if (!ok) {
    lost_ = true;
    points_.clear();
    model_.clear();
    out.pose = pose_;
    out.status = TrackStatus::Lost;
    return out;
  }
  pose_ = poseFromRvecTvec(rvec, tvec);
  points_.clear();
  model_.clear();
  for (int i : inliers) {
    points_.push_back(img[i]);
    model_.push_back(obj[i]);
  }
  out.quality = double(inliers.size()) / double(opt_.maxCorners);
  if (double(points_.size()) < opt_.reseedBelow * opt_.maxCorners) seed(gray, opt_.maxCorners - int(points_.size()));
  out.pose = pose_;
  out.status = wasLost ? TrackStatus::Recovered : TrackStatus::Tracked;
  return out;
}

}  // namespace fc
