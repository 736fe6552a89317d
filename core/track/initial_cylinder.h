#pragma once
// The starting cylinder from whatever the face detector gave (issue 5): the same cylinder
// whichever detector framed the face, and however it framed it. The detectors disagree on the box (BlazeFace's box,
// even mapped to the cascade's convention, framed the rendered astronaut 14 % wider and
// 10 px higher than the Haar cascade), and the tracker's pitch error follows the cylinder's
// width and vertical placement closely (docs/head-pose.md). The face's own points do not
// depend on the detector's framing habits: the cylinder is placed from the face's feature
// points when there are (initFeaturePoints' eye corners and mouth corners), else from the
// detector's own keypoints (BlazeFace's six), else from the box share measured on the
// cascade's box (kDetectorBoxCylinderShare).
//
// The feature points come first because they are the steadiest: BlazeFace's keypoints move
// with the window the detector ran on (up to a third of the eye distance between the
// letterboxed frame and the two square windows unless a re-framing pass, one more forward
// pass, steadies them), while the landmark network's points barely move with the box it
// was cropped from (the letterbox's box 6 % narrower and 15 px lower than the windows': eye
// and mouth centres within 0.7 px on the rendered astronaut).

#include <optional>
#include <vector>

#include "core/detect/face_detector.h"
#include "core/track/cylinder_model.h"

namespace fc {

// The image rectangle the cylinder spans: its silhouette's width and its height at the
// front, centred on the face. From the keypoints (when all six BlazeFace points are there
// and plausible: eyes apart, mouth below them) or else the central
// kDetectorBoxCylinderShare of the box's width at the box's full height.
cv::Rect2d cylinderSpanFromFace(const FaceCandidate& face);
// The same from the face's feature points (extendedFeaturePoints() order, 12 or 16, NaN =
// absent): the eye centres are the midpoints of each eye's corners, the mouth centre the
// midpoint of the mouth corners. nullopt when those are absent or not a face's (as for the
// keypoints: eyes apart, mouth below them, eye-to-mouth 0.5–2 × the eye distance).
std::optional<cv::Rect2d> cylinderSpanFromFeaturePoints(const std::vector<cv::Point2f>& points);

// The initial cylinder and frontal pose for the trackers (HeadTracker::initialise with a
// CylinderFit): fitCylinderToFaceBox over cylinderSpanFromFace's rectangle.
// faceWidthMm: the physical width of that span (sets the metric scale only).
CylinderFit initialCylinder(const FaceCandidate& face, const PinholeCamera& cam, double faceWidthMm = 150,
                            double verticalCurvature = 0);
// The same from the face's feature points when cylinderSpanFromFeaturePoints accepts them,
// else from `face` as above. What the cloning pipeline and `facecloner track` start from.
// relief: when given and the span comes from the feature points (the frame the relief is
// expressed in, face_relief.h), the face's relief is fitted onto the cylinder.
CylinderFit initialCylinder(const FaceCandidate& face, const std::vector<cv::Point2f>& featurePoints,
                            const PinholeCamera& cam, double faceWidthMm = 150, double verticalCurvature = 0,
                            std::shared_ptr<const FaceRelief> relief = nullptr);

// The keypoint proportions, measured on the VTK-rendered astronaut (640×480, frame 0) as the
// cascade box's cylinder expressed in BlazeFace's points: cylinder width 156 px over an eye
// distance of 79.5 px; centre 21 px below the eyes' midpoint over an eye-to-mouth distance of
// 89.9 px; height 208 px (docs/head-pose.md).
inline constexpr double kCylinderWidthPerEyeDistance = 1.96;
inline constexpr double kCylinderCentreBelowEyesPerEyeMouth = 0.235;
inline constexpr double kCylinderHeightPerEyeMouth = 2.31;

// The same cylinder in the landmark network's points (eye-corner midpoints, mouth-corner
// midpoint; the default detector's box, un-re-framed, the crop levelled on its eye keypoints):
// on that frame the network gives an eye distance of 86.35 px and an eye-to-mouth distance of
// 76.4 px (its mouth corners sit higher than BlazeFace's mouth keypoint), so the re-framed
// keypoints' cylinder (156 × 208 px, centre 19.9 px below the network's eyes) is 1.81 eye
// distances wide, centred 0.261 eye-to-mouth below the eyes and 2.72 eye-to-mouth high. Its
// centre is on the eyes-to-mouth midline at the centre's height (0.261 of the way to the
// mouth). The tracker is sensitive to a pixel of start: on the VTK harness (docs/head-pose.md)
// the midline's midpoint instead (the keypoints' rule, 2 px further left here) gave 12.2° summed
// over the nine cases' mean rotation errors against 10.3–10.4°, the eyes' midpoint 11.0°.
inline constexpr double kCylinderWidthPerEyeCornerDistance = 1.81;
inline constexpr double kCylinderCentreBelowEyesPerEyeCornerMouth = 0.261;
inline constexpr double kCylinderHeightPerEyeCornerMouth = 2.72;

}  // namespace fc
