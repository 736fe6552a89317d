#include "core/track/initial_cylinder.h"

#include "core/detect/blazeface_decoding.h"
#include "core/features/feature_points.h"

#include <cmath>

namespace fc {
namespace {

double distance(const cv::Point2f& a, const cv::Point2f& b) { return std::hypot(double(a.x - b.x), double(a.y - b.y)); }

// The span from an eye line and a mouth centre, with the proportions for those points.
struct SpanProportions {
  double widthPerEyeDistance, centreBelowEyesPerEyeMouth, heightPerEyeMouth;
  // Where along the eyes-to-mouth midline the centre's x is taken (0 = the eyes, 1 = the mouth).
  double centreAlongMidline;
};

std::optional<cv::Rect2d> spanFromEyesAndMouth(const cv::Point2f& re, const cv::Point2f& le, const cv::Point2f& mouth,
                                               const SpanProportions& k) {
  const cv::Point2f eyes = 0.5f * (re + le);
  const double eyeDist = distance(re, le), eyeMouth = distance(eyes, mouth);
  // A face's eye-to-mouth distance is about its eye distance (1.13 on the astronaut);
  // far outside that, the points are not a face's and the next source is the safer start.
  const bool plausible = eyeDist > 4 && mouth.y > eyes.y && eyeMouth > 0.5 * eyeDist && eyeMouth < 2 * eyeDist;
  if (!plausible) return std::nullopt;
  // The midline through the eyes' midpoint and the mouth: the nose tip is left out, it sits
  // off the line whenever the head is turned.
  const double cx = eyes.x + k.centreAlongMidline * (mouth.x - eyes.x);
  const double cy = eyes.y + k.centreBelowEyesPerEyeMouth * (mouth.y - eyes.y);
  const double w = k.widthPerEyeDistance * eyeDist, h = k.heightPerEyeMouth * eyeMouth;
  return cv::Rect2d(cx - w / 2, cy - h / 2, w, h);
}

bool finite(const cv::Point2f& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

std::optional<cv::Rect2d> cylinderSpanFromFeaturePoints(const std::vector<cv::Point2f>& p) {
  // extendedFeaturePoints() order: eye corners 4–7 (3.12, 3.8, 3.11, 3.7), mouth corners 8 and 10.
  if (p.size() < size_t(kMajorFeatureCount)) return std::nullopt;
  for (int i : {4, 5, 6, 7, 8, 10})
    if (!finite(p[i])) return std::nullopt;
  return spanFromEyesAndMouth(0.5f * (p[4] + p[5]), 0.5f * (p[6] + p[7]), 0.5f * (p[8] + p[10]),
                              {kCylinderWidthPerEyeCornerDistance, kCylinderCentreBelowEyesPerEyeCornerMouth,
                               kCylinderHeightPerEyeCornerMouth, kCylinderCentreBelowEyesPerEyeCornerMouth});
}

cv::Rect2d cylinderSpanFromFace(const FaceCandidate& face) {
  if (face.keypoints.size() == size_t(kBfKeypointCount))
    if (const auto span = spanFromEyesAndMouth(
            face.keypoints[kBfRightEye], face.keypoints[kBfLeftEye], face.keypoints[kBfMouthCentre],
            {kCylinderWidthPerEyeDistance, kCylinderCentreBelowEyesPerEyeMouth, kCylinderHeightPerEyeMouth, 0.5}))
      return *span;
  const cv::Rect2d b(face.box);
  const double w = kDetectorBoxCylinderShare * b.width;
  return {b.x + 0.5 * (b.width - w), b.y, w, b.height};
}

CylinderFit initialCylinder(const FaceCandidate& face, const PinholeCamera& cam, double faceWidthMm,
                            double verticalCurvature) {
  return fitCylinderToFaceBox(cylinderSpanFromFace(face), cam, faceWidthMm, verticalCurvature, 1.0);
}

CylinderFit initialCylinder(const FaceCandidate& face, const std::vector<cv::Point2f>& featurePoints,
                            const PinholeCamera& cam, double faceWidthMm, double verticalCurvature,
                            std::shared_ptr<const FaceRelief> relief) {
  const auto span = cylinderSpanFromFeaturePoints(featurePoints);
  CylinderFit fit = fitCylinderToFaceBox(span ? *span : cylinderSpanFromFace(face), cam, faceWidthMm, verticalCurvature, 1.0);
  if (span && relief && !relief->empty()) fit.cylinder.relief = std::move(relief);
  return fit;
}

}  // namespace fc
