#include "core/clone/model_motion_transfer.h"

#include <Eigen/Cholesky>

#include <stdexcept>

namespace fc {

ModelMotionTransfer::ModelMotionTransfer(std::vector<Eigen::Vector3d> modelPoints,
                                         std::vector<Eigen::Vector3d> facePoints, const PinholeCamera& camera)
    : model_(std::move(modelPoints)), face_(std::move(facePoints)), cam_(camera) {
  if (model_.size() != face_.size()) throw std::invalid_argument("ModelMotionTransfer: unpaired points");
}

HeadPose ModelMotionTransfer::facePose(const HeadPose& modelPose) const {
  if (empty()) return modelPose;
  // The rotation is kept: it is what the tracker measures well (0.5° on the yaw ±30° case);
  // the translation is what depends on the surface's depth. With R fixed, "face point i lands
  // on model point i's pixel (x, y normalised)" is linear in t: (R f + t)_x − x (R f + t)_z = 0,
  // and likewise for y.
  const Eigen::Matrix3d R = modelPose.R();
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  int n = 0;
  for (size_t i = 0; i < model_.size(); ++i) {
    const Eigen::Vector3d X = modelPose.apply(model_[i]);
    if (X.z() <= 1) continue;
    const double x = X.x() / X.z(), y = X.y() / X.z();
    const Eigen::Vector3d F = R * face_[i];
    const Eigen::Vector3d rx(1, 0, -x), ry(0, 1, -y);
    A += rx * rx.transpose() + ry * ry.transpose();
    b -= rx * rx.dot(F) + ry * ry.dot(F);
    ++n;
  }
  if (n < 6) return modelPose;
  HeadPose p = modelPose;
  p.translation = A.ldlt().solve(b);
  return p.translation.allFinite() && p.translation.z() > 0 ? p : modelPose;
}

}  // namespace fc
