// initialCylinder: the start cylinder from a detector's face, from its keypoints when it has
// them, else from the box share. (That the two starts agree on a rendered face, whichever
// detector framed it, is checked in rendered_sequence_test.cpp.)
#include "core/detect/blazeface_decoding.h"
#include "core/track/initial_cylinder.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace fc
