#pragma once
// Ground truth without a GPU: the textured avatar (default: the astronaut face) projected
// triangle by triangle with cv::warpAffine under a scripted 6-DoF trajectory, over a
// cluttered background, with optional lighting change and a moving occluder. The tracker's
// tests and benchmark use it; the VTK renderer (core/synth, ui/render) is the full-quality
// harness. Each triangle is drawn affinely (exact at vertices; the perspective error inside
// a 2–6 px triangle is far below a pixel), back faces culled, far triangles first.

#include "core/mesh/avatar_mesh.h"
#include "core/pose/head_pose.h"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace fc {

struct ProjectedFace {
  std::vector<Eigen::Vector3d> vertices;  // head frame, mm (mesh +Y up/+Z out → head y down/z in)
  std::vector<cv::Point2f> uv;            // texture pixels
  std::vector<cv::Vec3i> triangles;       // wound so that (b−a)×(c−a) points out of the face
  cv::Mat texture;                        // BGR
};

// rotationCentreDepthMm: how far behind the mesh's origin (its face plane) the head's
// centre of rotation lies; the head frame origin is put there.
ProjectedFace makeProjectedFace(const AvatarMesh& mesh, double rotationCentreDepthMm = 60);

// A textured cylinder of the tracker's own model (axis = head y, the face on the −z side):
// the case where the cylinder model is exact, so the tracker's own error can be isolated
// from the model's. The texture is stretched over ±thetaMaxDeg and the full height.
ProjectedFace makeProjectedCylinder(const cv::Mat& texture, double radiusMm, double halfHeightMm,
                                    double thetaMaxDeg = 80);

// Pixel bounding box of the face at `pose` (what a face detector would return).
cv::Rect faceBoxAt(const ProjectedFace& face, const HeadPose& pose, const PinholeCamera& cam);

// Draws the face into `frame` (BGR, the camera's size) at `pose`.
void drawProjectedFace(const ProjectedFace& face, const HeadPose& pose, const PinholeCamera& cam, cv::Mat& frame);

// A deterministic cluttered background (rectangles, discs, lines, noise).
cv::Mat trackingTestBackground(cv::Size size, unsigned seed = 7);

// One scripted case: the true pose per frame and what else happens in it.
struct SyntheticCase {
  std::string name;
  std::vector<HeadPose> truth;      // head → camera, frame 0 frontal
  std::vector<double> lightGain;    // per frame multiplier of the whole image (1 = none)
  std::vector<double> lightSlope;   // per frame left-to-right light gradient (0 = none)
  std::vector<cv::Rect> occluder;   // per frame occluder box (empty = none)
};

// Names: translation, yaw, pitch, roll, depth, combined, lighting, occluder, drift.
// `frames` <= 0 uses the case's default length (drift: 1000; others 120).
// The head starts frontal, `distanceMm` in front of the camera.
SyntheticCase makeSyntheticCase(const std::string& name, const ProjectedFace& face, const PinholeCamera& cam,
                                int frames = 0, double distanceMm = 500);
const std::vector<std::string>& syntheticCaseNames();

// Frame k of the case (rendered on demand: a 1000-frame case does not fit in memory).
cv::Mat renderSyntheticFrame(const SyntheticCase& c, int k, const ProjectedFace& face, const PinholeCamera& cam,
                             const cv::Mat& background);

}  // namespace fc
