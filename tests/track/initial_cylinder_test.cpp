// initialCylinder: the start cylinder from a detector's face, from the face's feature points
// when given, else its keypoints when it has them, else from the box share. (That the two starts agree on a rendered face, whichever
// detector framed it, is checked in rendered_sequence_test.cpp.)
#include "core/detect/blazeface_decoding.h"
#include "core/track/initial_cylinder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace fc {
namespace {

// A frontal face's six BlazeFace keypoints: eyes `eyeDist` apart at `eyes`, the mouth
// `eyeMouth` below, the nose between, the ears outside the eyes.
FaceCandidate faceWithKeypoints(cv::Point2f eyes, float eyeDist, float eyeMouth) {
  FaceCandidate f;
  f.box = cv::Rect2f(eyes.x - 1.3f * eyeDist, eyes.y - 0.6f * eyeDist, 2.6f * eyeDist, 2.6f * eyeDist);
  f.keypoints.resize(kBfKeypointCount);
  f.keypoints[kBfRightEye] = eyes + cv::Point2f(-eyeDist / 2, 0);
  f.keypoints[kBfLeftEye] = eyes + cv::Point2f(eyeDist / 2, 0);
  f.keypoints[kBfNoseTip] = eyes + cv::Point2f(0, 0.6f * eyeMouth);
  f.keypoints[kBfMouthCentre] = eyes + cv::Point2f(0, eyeMouth);
  f.keypoints[kBfRightEar] = eyes + cv::Point2f(-eyeDist, 0.15f * eyeDist);
  f.keypoints[kBfLeftEar] = eyes + cv::Point2f(eyeDist, 0.15f * eyeDist);
  return f;
}

TEST(InitialCylinder, WithoutKeypointsSpansTheBoxShare) {
  const PinholeCamera cam = PinholeCamera::forImage(640, 480);
  FaceCandidate f;
  f.box = cv::Rect2f(200, 100, 200, 210);
  const cv::Rect2d span = cylinderSpanFromFace(f);
  EXPECT_NEAR(span.width, kDetectorBoxCylinderShare * 200, 1e-9);
  EXPECT_NEAR(span.x + span.width / 2, 300, 1e-9);
  EXPECT_NEAR(span.y, 100, 1e-9);
  EXPECT_NEAR(span.height, 210, 1e-9);
  const CylinderFit a = initialCylinder(f, cam, 120);
  const CylinderFit b = fitCylinderToFaceBox(cv::Rect2d(f.box), cam, 120, 0, kDetectorBoxCylinderShare);
  EXPECT_NEAR((a.pose.translation - b.pose.translation).norm(), 0, 1e-9);
  EXPECT_NEAR(a.cylinder.halfHeight, b.cylinder.halfHeight, 1e-9);
}

TEST(InitialCylinder, FromKeypointsFollowsTheFaceNotTheBox) {
  const FaceCandidate f = faceWithKeypoints({320, 200}, 80, 90);
  const cv::Rect2d span = cylinderSpanFromFace(f);
  EXPECT_NEAR(span.x + span.width / 2, 320, 1e-4) << "centred on the eyes-mouth midline";
  EXPECT_NEAR(span.width, kCylinderWidthPerEyeDistance * 80, 1e-3);
  EXPECT_NEAR(span.height, kCylinderHeightPerEyeMouth * 90, 1e-3);
  EXPECT_GT(span.y + span.height / 2, 200) << "the centre lies below the eyes";
  EXPECT_LT(span.y + span.height / 2, 290) << "and above the mouth";

  // A detector that frames the same face differently gives the same cylinder.
  FaceCandidate wider = f;
  wider.box = cv::Rect2f(f.box.x - 20, f.box.y - 30, f.box.width + 40, f.box.height + 40);
  const cv::Rect2d span2 = cylinderSpanFromFace(wider);
  EXPECT_NEAR(span2.x, span.x, 1e-9);
  EXPECT_NEAR(span2.width, span.width, 1e-9);

  // The same face twice as large: twice the span, the same centre.
  const FaceCandidate big = faceWithKeypoints({320, 200}, 160, 180);
  const cv::Rect2d span3 = cylinderSpanFromFace(big);
  EXPECT_NEAR(span3.width, 2 * span.width, 1e-3);
  EXPECT_NEAR(span3.x + span3.width / 2, 320, 1e-4);
}

TEST(InitialCylinder, ImplausibleKeypointsFallBackToTheBox) {
  FaceCandidate upsideDown = faceWithKeypoints({320, 200}, 80, 90);
  std::swap(upsideDown.keypoints[kBfMouthCentre].y, upsideDown.keypoints[kBfRightEye].y);
  upsideDown.keypoints[kBfLeftEye].y = upsideDown.keypoints[kBfRightEye].y;
  FaceCandidate boxOnly = upsideDown;
  boxOnly.keypoints.clear();
  const cv::Rect2d a = cylinderSpanFromFace(upsideDown), b = cylinderSpanFromFace(boxOnly);
  EXPECT_NEAR(a.x, b.x, 1e-9);
  EXPECT_NEAR(a.width, b.width, 1e-9);
  FaceCandidate fewPoints = faceWithKeypoints({320, 200}, 80, 90);
  fewPoints.keypoints.resize(3);
  EXPECT_NEAR(cylinderSpanFromFace(fewPoints).width, kDetectorBoxCylinderShare * fewPoints.box.width, 1e-4);
}

TEST(InitialCylinder, TheCylinderSpansTheKeypointSpanInTheImage) {
  // The fitted cylinder's silhouette, projected, covers the span's width: the fit is exact.
  const PinholeCamera cam = PinholeCamera::forImage(640, 480);
  const FaceCandidate f = faceWithKeypoints({360, 220}, 70, 80);
  const cv::Rect2d span = cylinderSpanFromFace(f);
  const CylinderFit fit = initialCylinder(f, cam, 118);
  EXPECT_NEAR(fit.cylinder.radius, 59, 1e-9);
  // Rays through the span's left and right edges at its centre height graze the cylinder.
  const double v = span.y + span.height / 2;
  EXPECT_TRUE(fit.cylinder.rayHit(fit.pose, cam, span.x + 2, v).has_value());
  EXPECT_TRUE(fit.cylinder.rayHit(fit.pose, cam, span.x + span.width - 2, v).has_value());
  EXPECT_FALSE(fit.cylinder.rayHit(fit.pose, cam, span.x - 2, v).has_value());
  EXPECT_FALSE(fit.cylinder.rayHit(fit.pose, cam, span.x + span.width + 2, v).has_value());
}

// A frontal face's 16 feature points (extendedFeaturePoints() order) with the eye centres
// `eyeDist` apart at `eyes` and the mouth-corner midpoint `eyeMouth` below; NaN lids.
std::vector<cv::Point2f> featurePoints(cv::Point2f eyes, float eyeDist, float eyeMouth) {
  std::vector<cv::Point2f> p(16, cv::Point2f(NAN, NAN));
  const float corner = 0.3f * eyeDist;  // eye centre to each corner
  const cv::Point2f re = eyes + cv::Point2f(-eyeDist / 2, 0), le = eyes + cv::Point2f(eyeDist / 2, 0);
  p[4] = re + cv::Point2f(-corner, 0), p[5] = re + cv::Point2f(corner, 0);  // right eye outer, inner
  p[6] = le + cv::Point2f(-corner, 0), p[7] = le + cv::Point2f(corner, 0);  // left eye inner, outer
  const cv::Point2f mouth = eyes + cv::Point2f(0, eyeMouth);
  p[8] = mouth + cv::Point2f(-0.5f * eyeDist, 0), p[10] = mouth + cv::Point2f(0.5f * eyeDist, 0);
  p[9] = mouth + cv::Point2f(0, -8), p[11] = mouth + cv::Point2f(0, 10);
  for (int i = 0; i < 4; ++i) p[i] = eyes + cv::Point2f((i - 1.5f) * 0.4f * eyeDist, -0.3f * eyeDist);  // brows
  return p;
}

TEST(InitialCylinder, FromFeaturePointsFollowsTheirEyeAndMouthCorners) {
  const std::vector<cv::Point2f> pts = featurePoints({320, 200}, 86, 77);
  const auto span = cylinderSpanFromFeaturePoints(pts);
  ASSERT_TRUE(span.has_value());
  EXPECT_NEAR(span->x + span->width / 2, 320, 1e-4) << "centred on the eyes-mouth midline";
  EXPECT_NEAR(span->width, kCylinderWidthPerEyeCornerDistance * 86, 1e-3);
  EXPECT_NEAR(span->height, kCylinderHeightPerEyeCornerMouth * 77, 1e-3);
  EXPECT_NEAR(span->y + span->height / 2, 200 + kCylinderCentreBelowEyesPerEyeCornerMouth * 77, 1e-3);
  // The points win over the detector's keypoints and box: the face's own points, whatever
  // the detector did.
  const FaceCandidate elsewhere = faceWithKeypoints({100, 100}, 40, 45);
  const PinholeCamera cam = PinholeCamera::forImage(640, 480);
  const CylinderFit fromPoints = initialCylinder(elsewhere, pts, cam, 118);
  const CylinderFit direct = fitCylinderToFaceBox(*span, cam, 118, 0, 1.0);
  EXPECT_NEAR((fromPoints.pose.translation - direct.pose.translation).norm(), 0, 1e-9);
  // A rolled head: the centre follows the tilted midline, a share of the way to the mouth.
  std::vector<cv::Point2f> rolled = pts;
  for (int i : {8, 9, 10, 11}) rolled[i].x += 20;
  const auto tilted = cylinderSpanFromFeaturePoints(rolled);
  ASSERT_TRUE(tilted.has_value());
  EXPECT_NEAR(tilted->x + tilted->width / 2, 320 + kCylinderCentreBelowEyesPerEyeCornerMouth * 20, 1e-3);
}

TEST(InitialCylinder, MissingOrImplausibleFeaturePointsFallBackToTheDetectorsFace) {
  const FaceCandidate f = faceWithKeypoints({320, 200}, 80, 90);
  const PinholeCamera cam = PinholeCamera::forImage(640, 480);
  const CylinderFit fromFace = initialCylinder(f, cam, 118);
  auto fallsBack = [&](const std::vector<cv::Point2f>& pts) {
    const CylinderFit c = initialCylinder(f, pts, cam, 118);
    return (c.pose.translation - fromFace.pose.translation).norm() < 1e-9;
  };
  EXPECT_TRUE(fallsBack({}));
  std::vector<cv::Point2f> noMouth = featurePoints({320, 200}, 86, 77);
  noMouth[10] = cv::Point2f(NAN, NAN);
  EXPECT_FALSE(cylinderSpanFromFeaturePoints(noMouth).has_value());
  EXPECT_TRUE(fallsBack(noMouth));
  const std::vector<cv::Point2f> mouthAboveEyes = featurePoints({320, 200}, 86, -77);
  EXPECT_FALSE(cylinderSpanFromFeaturePoints(mouthAboveEyes).has_value());
  EXPECT_TRUE(fallsBack(mouthAboveEyes));
  EXPECT_FALSE(fallsBack(featurePoints({320, 200}, 86, 77)));
}

}  // namespace
}  // namespace fc
