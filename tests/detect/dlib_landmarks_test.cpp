// Real-data accuracy (issue 4): dlib's annotated test faces, never used for training.
#include <gtest/gtest.h>

#include <cmath>

#include "core/detect/blazeface_detector.h"
#include "core/detect/cascade_face_detector.h"
#include "core/detect/dlib_landmarks_xml.h"
#include "core/detect/landmark_evaluation.h"
#include "core/detect/skin_pca_face_detector.h"
#include "tests/detect/detect_test_data.h"

namespace fc {
namespace {

std::vector<AnnotatedImage> testingSet() {
  return readDlibLandmarksXml(test::dlibDir() / "testing_with_face_landmarks.xml");
}

// Options with every image-evidence stage off except (optionally) the detector's keypoints.
// The geometric stages (the landmark network is measured in its own test below).
FeatureInitOptions geometric() {
  FeatureInitOptions o;
  o.landmarks = LandmarkMethod::Geometric;
  return o;
}

FeatureInitOptions proportionsOnly(bool keypoints) {
  FeatureInitOptions o = geometric();
  o.useKeypoints = keypoints;
  o.useEyeAlignment = o.refineEyes = o.refineMouth = o.refineBrows = false;
  return o;
}

// The photos' faces are 9–13% of the image side: search down to 6%.
CascadeFaceDetector smallFaceCascade() {
  CascadeFaceDetector d;
  d.minFaceFraction = 0.06;
  return d;
}

TEST(DlibLandmarksXml, ReadsImagesBoxesAndSixtyEightPoints) {
  FC_REQUIRE_FILE(test::dlibDir() / "testing_with_face_landmarks.xml");
  const auto images = testingSet();
  ASSERT_EQ(images.size(), 5u);
  size_t faces = 0;
  for (const auto& img : images) {
    EXPECT_TRUE(std::filesystem::exists(img.file)) << img.file;
    for (const auto& f : img.faces) {
      ++faces;
      ASSERT_EQ(f.ibug.size(), 68u);
      // Landmarks lie in (or just around) the annotated box.
      const cv::Rect2f loose(f.box.x - f.box.width * 0.3f, f.box.y - f.box.height * 0.3f, f.box.width * 1.6f,
                             f.box.height * 1.6f);
      for (const auto& p : f.ibug) EXPECT_TRUE(loose.contains(p));
    }
  }
  EXPECT_EQ(faces, 25u);
  EXPECT_THROW(readDlibLandmarksXml("/nonexistent.xml"), DetectError);
}

TEST(DlibLandmarksXml, MapsIbugIndicesToTheFeaturePoints) {
  std::vector<cv::Point2f> ibug(68);
  for (int i = 0; i < 68; ++i) ibug[i] = cv::Point2f(float(i + 1), 0);  // x = 1-based index
  const auto fp = featurePointsFromIbug68(ibug);
  ASSERT_EQ(fp.size(), extendedFeaturePoints().size());
  for (size_t k = 0; k < fp.size(); ++k) EXPECT_EQ(int(fp[k].x), extendedFeaturePoints()[k].ibug68);
}

TEST(DlibFaces, CascadeDetectsNearlyAllAndPlacesThePoints) {
  FC_REQUIRE_FILE(test::dlibDir() / "testing_with_face_landmarks.xml");
  auto det = smallFaceCascade();
  const auto ev = evaluateLandmarks(testingSet(), det, geometric());
  const auto boxOnly = evaluateLandmarks(testingSet(), det, proportionsOnly(false));
  std::cout << "cascade: detection " << ev.detectionRate() << ", false positives " << ev.falsePositives
            << ", 12-point error/IOD mean " << ev.meanError() << " (frontal " << ev.meanError(true) << ", worst "
            << ev.worstError(true) << "), proportions only " << boxOnly.meanError() << "\n";
  // Measured 24/25 (the miss is a small, blurry 37-px face). The accuracy goal
  // (≤ 5% mean, ≤ 10% worst) is NOT reached (docs/detection.md): these bounds pin what is
  // measured now so a regression fails.
  EXPECT_GE(ev.detectionRate(), 0.92);
  EXPECT_LE(ev.falsePositives, 2);  // measured 1
  EXPECT_LT(ev.meanError(), 0.11);
  EXPECT_LT(ev.meanError(true), 0.10);
  // Image evidence must pay for itself.
  EXPECT_LT(ev.meanError(), boxOnly.meanError());
}

TEST(DlibFaces, BlazeFaceDetectsAllAndItsKeypointsAlignThePoints) {
  FC_REQUIRE_FILE(test::dlibDir() / "testing_with_face_landmarks.xml");
  BlazeFaceDetector det;
  det.minFaceFraction = 0.06;  // as for the cascade: these faces are small
  det.largeFacesFirst = false;  // every annotated face of the group photos
  det.refineKeypoints = true;  // the geometric stages' setting (facecloner detect --landmarks geometric)
  const auto ev = evaluateLandmarks(testingSet(), det, geometric());
  const auto boxOnly = evaluateLandmarks(testingSet(), det, proportionsOnly(false));
  const auto keypointsOnly = evaluateLandmarks(testingSet(), det, proportionsOnly(true));
  std::cout << "blazeface: detection " << ev.detectionRate() << ", false positives " << ev.falsePositives
            << ", 12-point error/IOD mean " << ev.meanError() << " (frontal " << ev.meanError(true) << ", worst "
            << ev.worstError(true) << "), box proportions only " << boxOnly.meanError() << ", keypoints only "
            << keypointsOnly.meanError() << "\n";
  // Measured 25/25 with 4 false positives, mean 6.6 % (frontal 6.0 %, worst 23.8 %)
  // (docs/detection.md); bounds with a margin. The goal (≤ 5 %, worst ≤ 10 %) is
  // NOT reached; these pin what is measured so a regression fails.
  EXPECT_GE(ev.detectionRate(), 0.96);
  EXPECT_LE(ev.falsePositives, 6);
  for (const auto& f : ev.faces)
    if (f.detected) EXPECT_TRUE(f.eyesFound) << "keypoints missing";
  EXPECT_LT(ev.meanError(), 0.075);
  EXPECT_LT(ev.meanError(true), 0.07);
  EXPECT_LT(ev.worstError(true), 0.30);
  // The keypoints must beat the box, and local evidence must add to the keypoints.
  EXPECT_LT(keypointsOnly.meanError(), boxOnly.meanError());
  EXPECT_LT(ev.meanError(), keypointsOnly.meanError());
  // Confidence must mean something: the 12 points given high confidence err less than those
  // given low confidence.
  const auto c = ev.errorByConfidence(0.75f);
  ASSERT_GT(c.above, 0);
  ASSERT_GT(c.below, 0);
  std::cout << "error of high-confidence points " << c.meanAbove << " (" << c.above << "), low " << c.meanBelow << " (" << c.below
            << ")\n";
  EXPECT_LT(c.meanAbove, c.meanBelow);
  // Re-framing each face for its keypoints must pay for its extra pass (measured 7.7 → 6.6 %).
  det.refineKeypoints = false;
  const auto noReframe = evaluateLandmarks(testingSet(), det, geometric());
  EXPECT_LT(ev.meanError(), noReframe.meanError());
}

TEST(DlibFaces, LandmarkNetworkMeetsTheAccuracyGoalsOnFrontalFaces) {
  FC_REQUIRE_FILE(test::dlibDir() / "testing_with_face_landmarks.xml");
  BlazeFaceDetector det;
  det.minFaceFraction = 0.06;
  det.largeFacesFirst = false;  // every annotated face of the group photos
  det.refineKeypoints = false;  // as facecloner detect runs it with the network (its keypoints level the crop)
  FeatureInitOptions cnn;
  cnn.landmarks = LandmarkMethod::Cnn;
  const auto ev = evaluateLandmarks(testingSet(), det, cnn);
  FeatureInitOptions noMirror = cnn;
  noMirror.cnnMirror = false;
  const auto single = evaluateLandmarks(testingSet(), det, noMirror);
  std::cout << "landmark network: detection " << ev.detectionRate() << ", 12-point error/IOD mean " << ev.meanError()
            << " (frontal " << ev.meanError(true) << ", worst " << ev.worstError(true) << "), without the mirror "
            << single.meanError() << " (frontal " << single.meanError(true) << ")\n";
  // The goals: ≤ 5 % mean and no point worse than 10 % on frontal faces. Measured
  // 25/25, mean 3.2 % (frontal 2.9 %): the mean goal is met. The worst frontal point is
  // 12.5 % (14.1 % before the crop was levelled on the eyes): that goal is NOT met; its bound
  // pins what is measured plus 1 % (the geometric stages: 23.8 %).
  EXPECT_GE(ev.detectionRate(), 0.96);
  EXPECT_LT(ev.meanError(true), 0.05);
  EXPECT_LT(ev.worstError(true), 0.135);
  EXPECT_LT(ev.meanError(), 0.05);
  for (const auto& f : ev.faces)
    if (f.detected)
      for (int k = 0; k < kMajorFeatureCount; ++k) EXPECT_TRUE(std::isfinite(f.pointError[k]));
  // The mirrored second opinion must pay for its cost (measured 3.4 → 3.2 %).
  EXPECT_LT(ev.meanError(), single.meanError());
  // Confidence (mirror agreement) must mean something: confident points err less.
  const auto c = ev.errorByConfidence(0.5f);
  ASSERT_GT(c.above, 0);
  ASSERT_GT(c.below, 0);
  std::cout << "landmark network: error of points with confidence >= 0.5 " << c.meanAbove << " (" << c.above << "), below "
            << c.meanBelow << " (" << c.below << ")\n";
  EXPECT_LT(c.meanAbove, c.meanBelow);
}

TEST(DlibFaces, SkinPcaDetectorIsMeasuredToo) {
  FC_REQUIRE_FILE(test::dlibDir() / "testing_with_face_landmarks.xml");
  auto det = SkinPcaFaceDetector::fromResources();
  const auto ev = evaluateLandmarks(testingSet(), det, proportionsOnly(false));
  std::cout << "skin-pca: detection " << ev.detectionRate() << ", false positives " << ev.falsePositives << "\n";
  // One person's skin and face, 30-px faces: it finds few (measured 4/25, against the
  // cascade's 24/25 above), which is why the cascade is the default.
  EXPECT_GT(ev.detectionRate(), 0.0);
  EXPECT_LT(ev.detectionRate(), 0.5);
}

}  // namespace
}  // namespace fc
