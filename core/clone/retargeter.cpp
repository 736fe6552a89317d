#include "core/clone/retargeter.h"

#include "core/features/feature_points.h"

namespace fc {
namespace {

const Eigen::Matrix3d kHeadToMesh = Eigen::Vector3d(1, -1, -1).asDiagonal();
const Eigen::Matrix3d kMirrorX = Eigen::Vector3d(-1, 1, 1).asDiagonal();

}  // namespace

Retargeter::Retargeter(const Rig& rig, const AvatarMesh& mesh) : rig_(rig) {
  const Positions rest = mesh.positions();
  deformer_ = RbfDeformer(rest, rigBasis(rig, rest), rig.rbf);
  iod_ = rigInterOcular(rig, rest);
  centre_ = mesh.bounds().center();
}

FeatureDisplacementsF Retargeter::centreDisplacements(const FeatureTable& dv, const RetargetSettings& s) const {
  const auto& defs = extendedFeaturePoints();
  FeatureDisplacementsF out(rig_.featureCount(), 3);
  for (int k = 0; k < rig_.featureCount(); ++k) {
    int f = rig_.correspondences[size_t(k)].feature;
    // Mirrored: the avatar's right point copies the subject's left one, reflected.
    if (s.mirror && f >= 0 && f < int(defs.size())) f = defs[size_t(f)].mirror;
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    if (f >= 0 && f < dv.rows()) d = dv.row(f).transpose();
    if (s.mirror) d = kMirrorX * d;
    if (!s.keepDepth) d.z() = 0;
    out.row(k) = (kHeadToMesh * d * (iod_ * s.gain)).cast<float>().transpose();
  }
  return out;
}

Eigen::Affine3d Retargeter::avatarTransform(const HeadPose& pose, const HeadPose& neutral, double faceIodMm,
                                            bool mirror) const {
  // Head rotation relative to the neutral one, then conjugated into the mesh frame.
  Eigen::Matrix3d Rrel = pose.R() * neutral.R().transpose();
  Eigen::Vector3d dt = (pose.translation - neutral.translation) * (iod_ / faceIodMm);
  Eigen::Matrix3d Rm = kHeadToMesh * Rrel * kHeadToMesh;
  Eigen::Vector3d tm = kHeadToMesh * dt;
  if (mirror) {
    Rm = kMirrorX * Rm * kMirrorX;
    tm = kMirrorX * tm;
  }
  Eigen::Affine3d T = Eigen::Affine3d::Identity();
  T.linear() = Rm;
  T.translation() = centre_ - Rm * centre_ + tm;
  return T;
}

}  // namespace fc
