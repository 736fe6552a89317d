#pragma once
// The avatar as the synthetic ground-truth harness sees it: rest vertices, triangles and the
// fixed change of frame from the mesh file's frame to the tracker's head frame. Everything
// here is plain geometry (no rendering), so the true 2D positions of any vertex and the true
// face silhouette come from the same numbers the renderer draws with.
//
// Mesh frame → head frame. Avatar files are +Y up, face looking toward +Z (OBJ habit). The
// head frame is OpenCV-like (x right, y down, the face looking toward the camera = −z), with
// its origin at the head centre and lengths in millimetres:
//     X_head = s · diag(1, −1, −1) · (X_mesh − c)
// c = centre of the rest mesh's bounding box (fixed at load: a deformed expression does not
//     move the head origin), s = millimetres per mesh unit (1 for the astronaut face, whose
//     units are already ≈ mm; unit-sized meshes such as Suzanne are scaled to a head width).
// diag(1,−1,−1) is a 180° rotation about x (determinant +1), so the triangle winding and the
// outward normals survive the change of frame.
// A HeadPose (core/pose) then maps head → camera: X_cam = R · X_head + t, so t is the head
// centre in the camera frame and a frontal head has R = I.

#include "core/mesh/avatar_mesh.h"
#include "core/pose/head_pose.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace fc {

// N×2 image positions (pixels, row i = vertex i), OpenCV pixel convention (x right, y down,
// pixel centres at integer coordinates).
using ImagePoints = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct HeadFrame {
  Eigen::Vector3d meshCentre = Eigen::Vector3d::Zero();  // c, in mesh units
  double mmPerUnit = 1.0;                                // s

  Eigen::Vector3d toHead(const Eigen::Vector3d& meshPoint) const;
  Positions toHeadPositions(const Positions& meshPoints) const;  // row-wise toHead
  Eigen::Vector3d toMesh(const Eigen::Vector3d& headPoint) const;
};

// Head width (mm) a unit-sized mesh is scaled to: a typical adult head's breadth.
constexpr double kDefaultHeadWidthMm = 150.0;

class SyntheticHead {
 public:
  // headWidthMm > 0 forces the scale (width of the rest bounding box in mm); 0 = automatic:
  // keep the units when the mesh is already head-sized in mm (widest extent > 50), else
  // scale it to kDefaultHeadWidthMm.
  explicit SyntheticHead(const AvatarMesh& avatar, double headWidthMm = 0);

  const HeadFrame& frame() const { return frame_; }
  const Positions& restVertices() const { return rest_; }  // mesh frame, mesh units
  const Triangles& triangles() const { return triangles_; }
  int vertexCount() const { return static_cast<int>(rest_.rows()); }
  Eigen::Vector3d extentMm() const { return extentMm_; }  // rest bounding-box size, head frame

  // Vertices in the head frame (mm). deformed (mesh frame, same row count) or null = rest.
  Positions headVertices(const Positions* deformed) const;
  // Vertices in the camera frame (mm) under the pose.
  Positions cameraVertices(const Positions* deformed, const HeadPose& pose) const;
  // True image positions of every vertex (pinhole projection, no occlusion test).
  ImagePoints projectVertices(const Positions* deformed, const HeadPose& pose, const PinholeCamera& camera) const;
  // Filled silhouette of the projected triangles (255 = face), camera-sized CV_8U mask.
  cv::Mat silhouette(const Positions* deformed, const HeadPose& pose, const PinholeCamera& camera) const;

  // Distance (mm) at which the rest head's height spans heightFraction of the image height.
  double defaultDistanceMm(const PinholeCamera& camera, double heightFraction = 0.45) const;
  // The frontal pose at the default distance, head centre on the optical axis: the start
  // pose of every scripted motion.
  HeadPose frontalPose(const PinholeCamera& camera) const;

 private:
  Positions rest_;
  Triangles triangles_;
  HeadFrame frame_;
  Eigen::Vector3d extentMm_;
};

}  // namespace fc
