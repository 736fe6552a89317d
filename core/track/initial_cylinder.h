#pragma once
// The starting cylinder from whatever the face detector gave (issue 5): the same cylinder
// whichever detector framed the face. The detectors disagree on the box (BlazeFace's box,
// even mapped to the cascade's convention, framed the rendered astronaut 14 % wider and
// 10 px higher than the Haar cascade), and the tracker's pitch error follows the cylinder's
// width and vertical placement closely (docs/head-pose.md). The face's own points do not
// depend on the detector's framing habits, so when the detector regressed them (BlazeFace's
// six keypoints) the cylinder is placed from them; otherwise from the box share measured on
// the cascade's box (kDetectorBoxCylinderShare).

#include "core/detect/face_detector.h"
#include "core/track/cylinder_model.h"

namespace fc {

// The image rectangle the cylinder spans: its silhouette's width and its height at the
// front, centred on the face. From the keypoints (when all six BlazeFace points are there
// and plausible: eyes apart, mouth below them) or else the central
// kDetectorBoxCylinderShare of the box's width at the box's full height.
cv::Rect2d cylinderSpanFromFace(const FaceCandidate& face);

// The initial cylinder and frontal pose for the trackers (HeadTracker::initialise with a
// CylinderFit): fitCylinderToFaceBox over cylinderSpanFromFace's rectangle.
// faceWidthMm: the physical width of that span (sets the metric scale only).
CylinderFit initialCylinder(const FaceCandidate& face, const PinholeCamera& cam, double faceWidthMm = 150,
                            double verticalCurvature = 0);

// The keypoint proportions, measured on the VTK-rendered astronaut (640×480, frame 0) as the
// cascade box's cylinder expressed in BlazeFace's points: cylinder width 156 px over an eye
// distance of 79.5 px; centre 21 px below the eyes' midpoint over an eye-to-mouth distance of
// 89.9 px; height 208 px (docs/head-pose.md).
inline constexpr double kCylinderWidthPerEyeDistance = 1.96;
inline constexpr double kCylinderCentreBelowEyesPerEyeMouth = 0.235;
inline constexpr double kCylinderHeightPerEyeMouth = 2.31;

}  // namespace fc
