// Both detectors on real photos: the astronaut (in the repo), photos without people, and
// inputs that are not images.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/detect/cascade_face_detector.h"
#include "core/detect/face_detector.h"
#include "core/detect/image_utils.h"
#include "core/detect/skin_pca_face_detector.h"
#include "tests/detect/detect_test_data.h"

namespace fc {
namespace {

// The astronaut's face, from the avatar's landmark positions (eyes to chin), for checking boxes
// independently of any detector: a box must contain the nose tip (~(224, 118) px).
const cv::Point2f kAstronautNose(224, 118);

cv::Mat astronaut() {
  cv::Mat m = cv::imread(test::astronautPhoto().string(), cv::IMREAD_COLOR);
  EXPECT_FALSE(m.empty());
  return m;
}

const char* kSceneryWithoutPeople[] = {"grand_canyon_3.jpg", "sunset.jpg", "snow.jpg", "skagen.jpg", "skagen_2.jpg"};

class EveryDetector : public ::testing::TestWithParam<DetectorKind> {};

TEST_P(EveryDetector, FindTheAstronautFace) {
  auto det = makeFaceDetector(GetParam());
  const auto faces = det->detect(astronaut());
  ASSERT_FALSE(faces.empty());
  const auto& best = faces.front();
  EXPECT_TRUE(best.box.contains(kAstronautNose)) << best.box;
  EXPECT_GT(best.box.width, 60);  // the face is ~95 px wide
  EXPECT_LT(best.box.width, 150);
  EXPECT_GT(best.score, 0.f);
  EXPECT_LE(best.score, 1.f);
  EXPECT_EQ(det->kind(), GetParam());
}

TEST_P(EveryDetector, FindTheAstronautInAGreyAndAShrunkCopy) {
  auto det = makeFaceDetector(GetParam());
  cv::Mat grey, small;
  cv::cvtColor(astronaut(), grey, cv::COLOR_BGR2GRAY);
  if (GetParam() != DetectorKind::SkinPca) {  // the skin detector needs colour, by design
    const auto faces = det->detect(grey);
    ASSERT_FALSE(faces.empty());
    EXPECT_TRUE(faces.front().box.contains(kAstronautNose));
  }
  cv::resize(astronaut(), small, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
  const auto faces = det->detect(small);
  ASSERT_FALSE(faces.empty());
  EXPECT_TRUE(faces.front().box.contains(kAstronautNose * 0.5f)) << faces.front().box;
}

TEST_P(EveryDetector, FindNoFaceInAUniformOrNoiseImage) {
  auto det = makeFaceDetector(GetParam());
  EXPECT_TRUE(det->detect(cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 120, 170))).empty());
  cv::Mat noise(480, 640, CV_8UC3);
  cv::randu(noise, 0, 255);
  EXPECT_TRUE(det->detect(noise).empty());
}

TEST_P(EveryDetector, RejectInputsThatAreNotImages) {
  auto det = makeFaceDetector(GetParam());
  EXPECT_THROW(det->detect(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(det->detect(cv::Mat(40, 40, CV_32FC3, cv::Scalar(0.5))), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Detect, EveryDetector, ::testing::Values(DetectorKind::Cascade, DetectorKind::SkinPca, DetectorKind::BlazeFace),
                         [](const auto& info) {
                           std::string n = toString(info.param);
                           n.erase(std::remove(n.begin(), n.end(), '-'), n.end());
                           return n;
                         });

TEST(CascadeFaceDetector, FindsNoFaceInPhotosWithoutPeople) {
  FC_REQUIRE_FILE(test::kphotoalbumDir() / "sunset.jpg");
  auto det = makeFaceDetector(DetectorKind::Cascade);
  for (const char* name : kSceneryWithoutPeople) {
    const cv::Mat bgr = cv::imread((test::kphotoalbumDir() / name).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(bgr.empty()) << name;
    EXPECT_TRUE(det->detect(bgr).empty()) << name;
  }
}

TEST(SkinPcaFaceDetector, FindsAtMostOneFalseFaceInFivePhotosWithoutPeople) {
  FC_REQUIRE_FILE(test::kphotoalbumDir() / "sunset.jpg");
  auto det = makeFaceDetector(DetectorKind::SkinPca);
  size_t falseFaces = 0;
  for (const char* name : kSceneryWithoutPeople) {
    const cv::Mat bgr = cv::imread((test::kphotoalbumDir() / name).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(bgr.empty()) << name;
    falseFaces += det->detect(bgr).size();
  }
  EXPECT_LE(falseFaces, 1u);
}

TEST(FaceDetector, MissingCascadeIsATypedError) {
  EXPECT_THROW(CascadeFaceDetector("haarcascades/no_such_cascade.xml"), DetectError);
}

TEST(FaceDetector, DefaultKindIsBlazeFace) {
  // BlazeFace measured better on the dlib faces and faster (docs/detection.md): the default.
  EXPECT_EQ(defaultDetectorKind(), DetectorKind::BlazeFace);
  EXPECT_STREQ(toString(DetectorKind::SkinPca), "skin-pca");
  for (DetectorKind k : {DetectorKind::Cascade, DetectorKind::SkinPca, DetectorKind::BlazeFace})
    EXPECT_EQ(detectorKindFromString(toString(k)), k);
  EXPECT_THROW(detectorKindFromString("haar"), std::invalid_argument);
}

TEST(ImageUtils, IntersectionOverUnion) {
  EXPECT_FLOAT_EQ(detail::intersectionOverUnion({0, 0, 10, 10}, {0, 0, 10, 10}), 1.f);
  EXPECT_FLOAT_EQ(detail::intersectionOverUnion({0, 0, 10, 10}, {5, 0, 10, 10}), 50.f / 150.f);
  EXPECT_FLOAT_EQ(detail::intersectionOverUnion({0, 0, 10, 10}, {20, 20, 5, 5}), 0.f);
}

}  // namespace
}  // namespace fc
