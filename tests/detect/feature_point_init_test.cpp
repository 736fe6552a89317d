// Feature-point initialisation on the astronaut photo, whose 16 points are known from the
// fitted avatar mesh (its texture coordinates are photo positions).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/detect/blazeface_detector.h"
#include "core/detect/face_detector.h"
#include "core/detect/face_frame.h"
#include "core/detect/face_model_training.h"
#include "core/detect/feature_point_init.h"
#include "core/detect/mean_shape.h"
#include "core/detect/part_templates.h"

namespace fc {
namespace {

const LabelledFacePhoto& astronaut() {
  static const LabelledFacePhoto a = astronautTrainingPhoto();
  return a;
}

// These tests are about the geometric stages; the landmark network has its own
// (landmark_net_test.cpp).
FeatureInitOptions geometric() {
  FeatureInitOptions o;
  o.landmarks = LandmarkMethod::Geometric;
  return o;
}

FeatureInitOptions noEvidence() {
  FeatureInitOptions o = geometric();
  o.useKeypoints = o.useEyeAlignment = o.refineEyes = o.refineMouth = o.refineBrows = false;
  return o;
}

double meanMajorError(const FeaturePoints2D& fp, const std::vector<cv::Point2f>& truth) {
  double s = 0;
  for (int k = 0; k < kMajorFeatureCount; ++k) s += cv::norm(fp.points[k] - truth[k]);
  return s / kMajorFeatureCount / interOcularDistance(truth);
}

TEST(FeaturePointInit, BlazeFaceKeypointsPlaceTheAstronautPoints) {
  const auto& a = astronaut();
  BlazeFaceDetector det;
  det.refineKeypoints = true;  // the geometric stages' setting
  const auto faces = det.detect(a.bgr);
  ASSERT_FALSE(faces.empty());
  const auto withKeypoints = initFeaturePoints(a.bgr, faces.front(), geometric());
  FeatureInitOptions noKeypoints = geometric();
  noKeypoints.useKeypoints = false;
  const auto fromBox = initFeaturePoints(a.bgr, faces.front(), noKeypoints);
  const double eK = meanMajorError(withKeypoints, a.feature), eB = meanMajorError(fromBox, a.feature);
  std::cout << "astronaut 12-point error / IOD from BlazeFace: keypoints " << eK << ", box + eye cascade " << eB << "\n";
  EXPECT_TRUE(withKeypoints.keypointsAligned);
  EXPECT_FALSE(fromBox.keypointsAligned);
  // Measured 4.4 %. The astronaut's points follow the avatar mesh's landmark convention, not
  // the iBUG annotations the keypoint shape was averaged from, so this is a loose bound.
  EXPECT_LT(eK, 0.11);
  // A candidate without keypoints falls back to the box (and the eye cascade).
  FaceCandidate bare = faces.front();
  bare.keypoints.clear();
  EXPECT_FALSE(initFeaturePoints(a.bgr, bare, geometric()).keypointsAligned);
}

TEST(FeaturePointInit, ReturnsSixteenPointsWithConfidencesInRange) {
  const auto fp = initFeaturePoints(astronaut().bgr, astronaut().faceBox);
  ASSERT_EQ(fp.points.size(), extendedFeaturePoints().size());
  ASSERT_EQ(fp.confidence.size(), fp.points.size());
  for (float c : fp.confidence) {
    EXPECT_GE(c, 0.f);
    EXPECT_LE(c, 1.f);
  }
}

TEST(FeaturePointInit, PlacesTheAstronautPointsCloseToTheTruth) {
  const auto& a = astronaut();
  const auto boxOnly = initFeaturePoints(a.bgr, a.faceBox, noEvidence());
  const auto full = initFeaturePoints(a.bgr, a.faceBox, geometric());
  const double eBox = meanMajorError(boxOnly, a.feature), eFull = meanMajorError(full, a.feature);
  std::cout << "astronaut 12-point error / IOD: proportions only " << eBox << ", all stages " << eFull << "\n";
  EXPECT_TRUE(full.eyesFound);
  EXPECT_LT(eBox, 0.15);
  EXPECT_LT(eFull, 0.08);
  EXPECT_LE(eFull, eBox);
  // Evidence raises confidence.
  EXPECT_GT(full.confidence[kRightEyeOuter], boxOnly.confidence[kRightEyeOuter]);
}

TEST(FeaturePointInit, MirroredPhotoGivesMirroredPoints) {
  const auto& a = astronaut();
  cv::Mat flipped;
  cv::flip(a.bgr, flipped, 1);
  const float w = float(a.bgr.cols);
  const cv::Rect2f box(w - a.faceBox.x - a.faceBox.width, a.faceBox.y, a.faceBox.width, a.faceBox.height);
  const auto fp = initFeaturePoints(a.bgr, a.faceBox, geometric()), fm = initFeaturePoints(flipped, box, geometric());
  const double iod = interOcularDistance(fp.points);
  const auto& defs = extendedFeaturePoints();
  for (size_t i = 0; i < defs.size(); ++i) {
    const cv::Point2f m = fm.points[defs[i].mirror];
    const cv::Point2f back(w - 1 - m.x, m.y);
    EXPECT_LT(cv::norm(back - fp.points[i]) / iod, 0.08) << defs[i].name;
  }
}

TEST(FeaturePointInit, PointsFollowTheBox) {
  // Shifting the image and the box together shifts every point by the same amount.
  const auto& a = astronaut();
  cv::Mat shifted = cv::Mat::zeros(a.bgr.rows + 40, a.bgr.cols + 60, a.bgr.type());
  a.bgr.copyTo(shifted(cv::Rect(60, 40, a.bgr.cols, a.bgr.rows)));
  const auto fp = initFeaturePoints(a.bgr, a.faceBox, geometric());
  const auto fs = initFeaturePoints(shifted, a.faceBox + cv::Point2f(60, 40), geometric());
  for (size_t i = 0; i < fp.points.size(); ++i) EXPECT_LT(cv::norm(fs.points[i] - fp.points[i] - cv::Point2f(60, 40)), 1.0);
}

TEST(MeanShape, CalibratedShapeIsPlausible) {
  const MeanShape& m = MeanShape::current();
  ASSERT_GT(m.faces, 0) << "resources/detect/mean_shape.yml missing: textbook proportions in use";
  const auto& p = m.points;
  // Image left is the subject's right: x order of the eye corners, brows above eyes above
  // mouth, all inside the box (with a margin for the chin-side lower lip).
  EXPECT_LT(p[4].x, p[5].x);
  EXPECT_LT(p[5].x, p[6].x);
  EXPECT_LT(p[6].x, p[7].x);
  EXPECT_LT(p[0].y, p[4].y);
  EXPECT_LT(p[4].y, p[9].y);
  EXPECT_LT(p[9].y, p[11].y);
  for (const auto& q : p) {
    EXPECT_GT(q.x, 0.f);
    EXPECT_LT(q.x, 1.f);
    EXPECT_GT(q.y, 0.f);
    EXPECT_LT(q.y, 1.1f);
  }
}

TEST(FaceFrame, CanonicalCropPutsTheEyesLevelAtFixedPixels) {
  const auto& a = astronaut();
  const FaceFrame f = FaceFrame::fromFeaturePoints(a.feature);
  // Round trip units ↔ image.
  const cv::Point2f p(200, 150);
  EXPECT_LT(cv::norm(f.toImage(f.toUnits(p)) - p), 1e-3);
  // The eye centres map to (∓0.5, 0).
  const cv::Point2d r = f.toUnits((a.feature[4] + a.feature[5] + a.feature[12] + a.feature[14]) / 4);
  EXPECT_NEAR(r.x, -0.5, 1e-6);
  EXPECT_NEAR(r.y, 0.0, 1e-6);
  EXPECT_EQ(canonicalCrop(cv::Mat(a.bgr.size(), CV_8U, cv::Scalar(7)), f).size(), canonicalCropSize());
}

TEST(PartTemplates, ShippedTemplatesCoverFiveParts) {
  const PartTemplates* t = PartTemplates::current();
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->parts.size(), 5u);
  for (const auto& p : t->parts) {
    EXPECT_FALSE(p.patch.empty()) << p.name;
    EXPECT_FALSE(p.points.empty()) << p.name;
  }
}

}  // namespace
}  // namespace fc
