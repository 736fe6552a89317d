#pragma once
// Which way an avatar faces. Mesh files are usually +Y up with the face toward +Z (OBJ habit,
// what SyntheticHead assumes), but not always: a scan may face −Y or +X. The orientation is a
// rotation of the head frame that brings the avatar's facing axis toward the camera and its
// up axis up in the image, used as the start of every view's HeadPose.

#include "core/pose/head_pose.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace fc {

struct MeshOrientation {
  Eigen::Vector3d facing{0, 0, 1};  // mesh frame: the direction the face looks
  Eigen::Vector3d up{0, 1, 0};      // mesh frame: the top of the head (perpendicular to facing)
  double rollDeg = 0;               // extra turn about the viewing axis found from the eyes

  // "+Z", "-Y", ...: the facing axis, for people.
  std::string facingName() const;
  // Head frame → camera rotation of a frontal view of this orientation (SyntheticHead's head
  // frame is diag(1, −1, −1) of the mesh frame; a +Z-facing, +Y-up avatar gives identity).
  Eigen::Matrix3d frontalRotation() const;
};

// The six axis facings, +Z first (the usual one); each with a conventional up: +Y for the
// horizontal facings, and for ±Y facings (a face lying down) the axis whose top is −Z / +Z.
const std::vector<MeshOrientation>& axisOrientations();

}  // namespace fc
