#pragma once
// HeadPose ↔ OpenCV's (rvec, tvec) and intrinsics matrix, for calib3d calls (solvePnP).

#include "core/pose/head_pose.h"

#include <opencv2/core.hpp>

namespace fc {

inline cv::Matx33d cameraMatrix(const PinholeCamera& c) { return {c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1}; }

inline HeadPose poseFromRvecTvec(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  HeadPose p;
  const Eigen::Vector3d w(rvec[0], rvec[1], rvec[2]);
  const double a = w.norm();
  if (a > 1e-15) p.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(a, w / a));
  p.translation = {tvec[0], tvec[1], tvec[2]};
  return p;
}

inline void rvecTvecFromPose(const HeadPose& p, cv::Vec3d& rvec, cv::Vec3d& tvec) {
  const Eigen::AngleAxisd aa(p.rotation);
  const Eigen::Vector3d w = aa.axis() * aa.angle();
  rvec = {w.x(), w.y(), w.z()};
  tvec = {p.translation.x(), p.translation.y(), p.translation.z()};
}

}  // namespace fc
