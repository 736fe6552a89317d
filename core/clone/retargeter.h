#pragma once
// Retargeting (paper §4, last step): δv drives the rig's RBF deformation, the head pose the
// avatar's rigid transform. Works for any rig (human face, Suzanne): δv is in inter-ocular
// distances, so it is scaled by the avatar's own IOD (its outer-eye-corner feature vertices)
// and turned from the head frame (x right, y down, z away from the camera) into the mesh
// frame (+y up, face toward +z): F = diag(1, −1, −1), the same change of frame as
// core/synth's SyntheticHead.

#include "core/clone/known_expressions.h"
#include "core/pose/head_pose.h"
#include "core/rig/rbf_deformer.h"
#include "core/rig/rig.h"

#include <Eigen/Geometry>

namespace fc {

struct RetargetSettings {
  double gain = 1.0;      // expression amplification (1 = as measured)
  bool mirror = false;    // avatar as in a mirror: left/right points swap and x flips (pose too)
  bool keepDepth = true;  // false: drop δv's z (the part a single camera only infers from the face prior)
};

class Retargeter {
 public:
  // Solves the rig's RBF system once (RbfDeformer). Throws like RbfDeformer and
  // std::invalid_argument when the rig lacks the outer eye corners.
  Retargeter(const Rig& rig, const AvatarMesh& mesh);

  const Rig& rig() const { return rig_; }
  int vertexCount() const { return deformer_.vertexCount(); }
  double interOcular() const { return iod_; }  // avatar IOD, mesh units
  const Eigen::Vector3d& restCentre() const { return centre_; }
  const RbfDeformer& deformer() const { return deformer_; }

  // δv (head frame, IODs, one row per extended feature) → the rig's K×3 centre displacements
  // (mesh frame, mesh units).
  FeatureDisplacementsF centreDisplacements(const FeatureTable& dv, const RetargetSettings& s) const;
  void deform(const FeatureDisplacementsF& d, PositionsF& out) const { deformer_.deform(d, out); }

  // The avatar's rigid motion for a head pose, relative to the neutral pose: a rotation about
  // the avatar's rest centre by the head's rotation (in the mesh frame), and the head's
  // translation scaled from face millimetres to avatar units by the two IODs.
  Eigen::Affine3d avatarTransform(const HeadPose& pose, const HeadPose& neutral, double faceIodMm,
                                  bool mirror) const;

 private:
  Rig rig_;
  RbfDeformer deformer_;
  double iod_ = 1;
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
};

}  // namespace fc
