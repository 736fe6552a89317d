#pragma once
// The cylinder-mapped template (paper eq. 1, 5): the pixels of the face region at time t,
// each tied to the cylinder surface point that projects to it, so that the template can be
// re-projected under any head motion. One point set per pyramid level.

#include "core/track/cylinder_model.h"
#include "core/track/tracking_pyramid.h"

#include <Eigen/Core>

#include <vector>

namespace fc {

struct TemplateLevel {
  std::vector<Eigen::Vector3d> points;  // head frame, on the cylinder
  std::vector<Eigen::Vector3d> normals; // outward unit normals there (head frame)
  std::vector<float> intensity;         // grey level I(u, t) at the point's pixel
};

struct CylinderTemplate {
  std::vector<TemplateLevel> levels;  // same indexing as TrackingPyramid::levels
  HeadPose pose;                      // the pose it was sampled at
  bool empty() const { return levels.empty() || levels[0].points.empty(); }
};

struct TemplateOptions {
  int maxPointsPerLevel = 2000;  // pixel stride chosen per level to stay under this
  double minFacing = 0.35;       // skip grazing surface (cos of normal vs view ray)
  // The face is an oval on the cylinder: |theta|/thetaMax and |y|/(heightFraction ·
  // halfHeight) inside the unit circle. It keeps the box corners (background, hair) out of
  // the template, and the parts a vertical cylinder fits worst: the sides that fall away
  // steeply at large yaw, the forehead top and the chin (which recede). 70° and 0.75 (were
  // 75° and 0.8) measured on the VTK yaw, pitch, roll and combined cases together, with
  // their neighbours (65–70°, 0.7–0.8) to check it is not one lucky setting:
  // docs/head-pose.md, "What moved the error".
  double thetaMaxDeg = 70;
  double heightFraction = 0.75;
};

// exclude: optional level-0 CV_8U mask, non-zero where pixels must not enter the template
// (outliers of the last registration: an occluder is kept out of the template this way).
CylinderTemplate sampleCylinderTemplate(const TrackingPyramid& pyr, const CylinderModel& cyl,
                                        const HeadPose& pose, const TemplateOptions& opt = {},
                                        const cv::Mat& exclude = cv::Mat());

// Level-0 pixel box around the projection of the cylinder's face side at `pose`, grown by
// `margin` pixels (where the head can be in the next frame).
cv::Rect projectedFaceRect(const CylinderModel& cyl, const HeadPose& pose, const PinholeCamera& cam,
                           int margin);

}  // namespace fc
