#include "core/track/initial_cylinder.h"

#include "core/detect/blazeface_decoding.h"

#include <cmath>

namespace fc {
namespace {

double distance(const cv::Point2f& a, const cv::Point2f& b) { return std::hypot(double(a.x - b.x), double(a.y - b.y)); }

}  // namespace

cv::Rect2d cylinderSpanFromFace(const FaceCandidate& face) {
  if (face.keypoints.size() == size_t(kBfKeypointCount)) {
    const cv::Point2f& re = face.keypoints[kBfRightEye];
    const cv::Point2f& le = face.keypoints[kBfLeftEye];
    const cv::Point2f& mouth = face.keypoints[kBfMouthCentre];
    const cv::Point2f eyes = 0.5f * (re + le);
    const double eyeDist = distance(re, le), eyeMouth = distance(eyes, mouth);
    // A face's eye-to-mouth distance is about its eye distance (1.13 on the astronaut);
    // far outside that, the keypoints are not a face's and the box is the safer start.
    const bool plausible = eyeDist > 4 && mouth.y > eyes.y && eyeMouth > 0.5 * eyeDist && eyeMouth < 2 * eyeDist;
    if (plausible) {
      // The midline through the eyes' midpoint and the mouth: the nose tip is left out,
      // it sits off the line whenever the head is turned.
      const double cx = 0.5 * (eyes.x + mouth.x);
      const double cy = eyes.y + kCylinderCentreBelowEyesPerEyeMouth * (mouth.y - eyes.y);
      const double w = kCylinderWidthPerEyeDistance * eyeDist, h = kCylinderHeightPerEyeMouth * eyeMouth;
      return {cx - w / 2, cy - h / 2, w, h};
    }
  }
  const cv::Rect2d b(face.box);
  const double w = kDetectorBoxCylinderShare * b.width;
  return {b.x + 0.5 * (b.width - w), b.y, w, b.height};
}

CylinderFit initialCylinder(const FaceCandidate& face, const PinholeCamera& cam, double faceWidthMm,
                            double verticalCurvature) {
  return fitCylinderToFaceBox(cylinderSpanFromFace(face), cam, faceWidthMm, verticalCurvature, 1.0);
}

}  // namespace fc
