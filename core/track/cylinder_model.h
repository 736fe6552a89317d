#pragma once
// The cylindrical head model (paper §2; La Cascia et al. 2000; Xiao, Kanade & Cohn 2002).
// In the head frame (see head_pose.h) the cylinder's axis is the y axis (down), centred on
// the origin; the face is the half facing the camera at the first frame (head -z).
// A surface point is addressed by (theta, y): x = r sin(theta), z = -r cos(theta), so
// theta = 0 is the face's vertical midline and positive theta is toward the image's right.

#include "core/pose/head_pose.h"
#include "core/track/face_relief.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <memory>
#include <optional>

namespace fc {

struct CylinderModel {
  double radius = 75;      // mm
  double halfHeight = 90;  // mm, along the axis
  // 0: the paper's cylinder. > 0: the surface curves back vertically as an ellipsoid of
  // revolution about the axis with this vertical semi-axis (radius at height y is
  // radius·sqrt(1 − y²/b²)). A vertical cylinder has no depth change from brow to chin, so
  // pitch and vertical translation look nearly alike to it; measured in docs/head-pose.md.
  double verticalSemiAxis = 0;
  // Set: the face's relief on the cylinder (face_relief.h), ρ(θ, y) = radius · (1 + h(θ, y /
  // halfHeight)); the surface is then the mean face fitted onto the cylinder, and
  // verticalSemiAxis is ignored. Shared, immutable: a model is copied freely.
  std::shared_ptr<const FaceRelief> relief;

  Eigen::Vector3d surfacePoint(double theta, double y) const;  // |y| < verticalSemiAxis if set
  // Outward unit normal at a head-frame surface point.
  Eigen::Vector3d normalAt(const Eigen::Vector3d& headPoint) const;
  // The head-frame point of the cylinder's camera-facing side seen through pixel (u, v)
  // with the head at `pose`, if the ray hits within the height. Front = nearest hit.
  std::optional<Eigen::Vector3d> rayHit(const HeadPose& pose, const PinholeCamera& cam, double u,
                                        double v) const;
  // cos of the angle between the outward normal and the direction to the camera (1 = faces
  // the camera, <= 0 = seen edge-on or from behind).
  double facing(const HeadPose& pose, const Eigen::Vector3d& headPoint) const;

  // The camera seen from the head frame at one pose: what rayHit and facing derive from the
  // pose on every call, derived once for the thousands of rays of a template.
  struct HeadFrameCamera {
    Eigen::Matrix3d rt;      // camera → head rotation (Rᵀ)
    Eigen::Vector3d centre;  // the camera centre in the head frame
  };
  static HeadFrameCamera headFrameCamera(const HeadPose& pose);
  // hint (relief only; ignored by the quadrics): in, the ray parameter where a neighbouring
  // pixel's ray hit (NaN: none); out, this ray's (NaN on a miss). Rays cast row by row
  // start their search there.
  std::optional<Eigen::Vector3d> rayHit(const HeadFrameCamera& hc, const PinholeCamera& cam, double u, double v,
                                        double* hint = nullptr) const;
  double facing(const HeadFrameCamera& hc, const Eigen::Vector3d& headPoint) const;

 private:
  // rayHit on the relief: o, d the ray's origin and direction in the head frame.
  std::optional<Eigen::Vector3d> reliefHit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* hint) const;
};

struct CylinderFit {
  CylinderModel cylinder;
  HeadPose pose;  // frontal (R = I), axis through the box centre's ray
};

// Fits the cylinder to a face box (paper §2): the face width is the cylinder's diameter,
// which fixes the distance once a physical face width is assumed (faceWidthMm: the metric
// scale cannot be seen from one image; 150 mm is an adult face's cheek-to-cheek width).
// The projected silhouette of the cylinder then spans the box width exactly.
// verticalCurvature > 0 makes the surface an ellipsoid with vertical semi-axis
// verticalCurvature × the fitted half height (0 = the paper's cylinder).
// boxWidthShare: the cylinder spans only the central share of the box's width (and then
// faceWidthMm is the width of that part). A face is flat in the middle and falls away
// steeply at the sides; a cylinder as wide as the whole face is too curved for the middle,
// which carries the texture, and that shape error turned into rotation error (the yaw case
// leaked 3.5° into pitch). Measured in docs/head-pose.md.
CylinderFit fitCylinderToFaceBox(const cv::Rect2d& faceBox, const PinholeCamera& cam,
                                 double faceWidthMm = 150, double verticalCurvature = 0,
                                 double boxWidthShare = 1);

// Shares measured on the VTK-rendered astronaut (docs/head-pose.md): of the face
// detector's box (the Haar cascade's, about 1.17 × the face's silhouette width; initialCylinder
// uses it for every detector without keypoints), and of the face silhouette's own bounding box.
inline constexpr double kDetectorBoxCylinderShare = 0.75;
inline constexpr double kSilhouetteBoxCylinderShare = 0.88;

}  // namespace fc
