#pragma once
// Head pose and camera conventions shared by the synthetic renderer, the trackers, the
// cloning pipeline and every file they write. One place, so no module guesses.
//
// Camera frame: OpenCV's — x right, y down, z forward (into the scene), origin at the
// optical centre, lengths in millimetres.
// HeadPose: the rigid transform head → camera, X_cam = R · X_head + t. The head frame is
// the camera frame at the reference (first) frame translated to the head centre, so a
// frontal head at the reference has R = I.
// Euler angles (for people to read only; the quaternion is the truth):
//   R = Ry(yaw) · Rx(pitch) · Rz(roll), each a right-handed rotation about the camera axis
//   yaw about +y (down), pitch about +x (right), roll about +z (forward), in degrees.
//   So positive yaw turns the nose (head -z) toward the image's left (-x); see tests/pose.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fc {

struct EulerDeg {
  double yaw = 0, pitch = 0, roll = 0;
};

struct HeadPose {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // mm, camera frame

  Eigen::Matrix3d R() const { return rotation.toRotationMatrix(); }
  Eigen::Vector3d apply(const Eigen::Vector3d& headPoint) const { return rotation * headPoint + translation; }
  HeadPose inverse() const;
  HeadPose operator*(const HeadPose& rhs) const;  // this ∘ rhs

  static HeadPose fromEuler(const EulerDeg& e, const Eigen::Vector3d& t = Eigen::Vector3d::Zero());
  EulerDeg euler() const;
};

// Pinhole intrinsics. The project default: focal = image width (pixels), principal point
// at the image centre, square pixels, no distortion.
struct PinholeCamera {
  double fx = 640, fy = 640, cx = 320, cy = 240;
  int width = 640, height = 480;

  static PinholeCamera forImage(int width, int height, double focalPx = 0);
  Eigen::Vector2d project(const Eigen::Vector3d& camPoint) const {
    return {fx * camPoint.x() / camPoint.z() + cx, fy * camPoint.y() / camPoint.z() + cy};
  }
};

// Angle of the relative rotation between two poses, degrees.
double rotationErrorDeg(const HeadPose& a, const HeadPose& b);

}  // namespace fc
