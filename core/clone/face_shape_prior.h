#pragma once
// The depth of the face in the pose-stabilised frame. Eq. 13–16 need the 3D position v_p of
// a feature point seen in the image, and one camera cannot see depth: the head tracker's
// cylinder gives one answer, but a face is not a cylinder (the eyes sit ≈ 20 mm behind the
// nose tip, the mouth corners curve back), and under a 30° turn each millimetre of depth
// error moves a point by sin 30° = 0.5 mm in the image — read as expression. So, as
// MediaPipe does with its canonical face, a generic face mesh (by default the built-in
// astronaut face, a MediaPipe-topology adult face) is fitted to the neutral feature points
// and used for depth; the cylinder only fills the margin outside that mesh.

#include "core/mesh/avatar_mesh.h"
#include "core/pose/head_pose.h"
#include "core/synth/synthetic_head.h"

#include <opencv2/core.hpp>

#include <filesystem>
#include <vector>

namespace fc {

struct FaceShapePrior {
  Positions vertices;               // mesh frame (+y up, face toward +z), any unit
  Triangles triangles;
  std::vector<int> featureVertex;   // per extendedFeaturePoints() entry: vertex, or -1
};

// A prior from a mesh and its landmarks.json (core/rig's seedCorrespondences format).
FaceShapePrior loadFaceShapePrior(const std::filesystem::path& meshPath, const std::filesystem::path& landmarksPath);
// The built-in default avatar with its landmarks.
FaceShapePrior defaultFaceShapePrior();

// The prior placed in the camera frame at the neutral frame: X_cam = s·F·(X_mesh − m̄) + C,
// F = diag(1, −1, −1) (mesh frame → OpenCV-like frame), with s and C fitted by least squares
// so that the prior's feature vertices project onto the neutral image points, and the
// prior's frontmost vertex (nose tip) at depth frontDepthMm (from the head model: the
// cylinder's front on its axis). NaN image points are skipped; at least 4 are needed.
struct PlacedPrior {
  Positions cameraVertices;  // N×3, mm
  double scale = 1;          // s, mm per prior unit
  double rmsPx = 0;          // reprojection error of the fitted feature vertices
};
PlacedPrior placePrior(const FaceShapePrior& prior, const std::vector<cv::Point2f>& neutralImagePoints,
                       const PinholeCamera& camera, double frontDepthMm);

}  // namespace fc
