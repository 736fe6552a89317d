#pragma once
// A head tracker's pose is a rigid motion of ITS surface model (the CHM's cylinder), found by
// making that surface's texture line up in the image. The stabilised frame moves a different
// surface (the face prior), and a rigid motion is only meaningful with the surface it was
// measured on: the cylinder puts the eyes' texture at its front, ≈ 25 mm nearer than the face
// does, so the same yaw needs another translation to move them as seen (ω × 25 mm ≈ 12 mm
// at 30°: that was the CHM's yaw cross-talk, docs/cloning.md). This converts: the motion of
// the face surface that best reproduces, in the image, the tracker's motion of its model.
//
// Pairs: the model's and the face's head-frame points seen through the same pixel of the
// neutral frame (so at the neutral pose both project alike). For a pose, each model point is
// projected at that pose and the face point must land there. Only the translation is solved
// (linear least squares): a full PnP also re-fitted the rotation to the cylinder's motion
// field, whose curvature is not the face's, and that cost 5° of yaw and 3° of roll at 30°
// (yaw ±30° cross-talk 1.91 % instead of 0.71 %).

#include "core/pose/head_pose.h"

#include <Eigen/Core>

#include <vector>

namespace fc {

class ModelMotionTransfer {
 public:
  ModelMotionTransfer() = default;
  ModelMotionTransfer(std::vector<Eigen::Vector3d> modelPoints, std::vector<Eigen::Vector3d> facePoints,
                      const PinholeCamera& camera);

  bool empty() const { return model_.size() < 6; }
  int pairCount() const { return int(model_.size()); }
  // The face surface's pose for the tracker's `modelPose`; modelPose itself when empty().
  HeadPose facePose(const HeadPose& modelPose) const;

 private:
  std::vector<Eigen::Vector3d> model_, face_;
  PinholeCamera cam_;
};

}  // namespace fc
