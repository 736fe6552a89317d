// The skin-colour histogram: trained labels, held-out people, images without people, and
// lighting changes against the fixed YCrCb box it must beat.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/detect/dlib_landmarks_xml.h"
#include "core/detect/face_detector.h"
#include "core/detect/face_model_training.h"
#include "core/detect/skin_model.h"
#include "core/detect/skin_regions.h"
#include "tests/detect/detect_test_data.h"

namespace fc {
namespace {

const SkinModel& shippedModel() {
  static const SkinModel m = SkinModel::load(detectResourceDir() / "skin_model.yml");
  return m;
}

cv::Mat skinDecision(const SkinModel& m, const cv::Mat& bgr) {
  cv::Mat p = m.backProject(bgr), out;
  cv::threshold(p, out, SkinRegionOptions().probabilityThreshold, 255, cv::THRESH_BINARY);
  return out;
}

double fractionOn(const cv::Mat& decision, const cv::Mat& where) {
  const double n = cv::countNonZero(where);
  cv::Mat both;
  cv::bitwise_and(decision, where, both);
  return n > 0 ? cv::countNonZero(both) / n : 0.0;
}

// Every pixel scaled by k: dimmer (k < 1) light of the same colour.
cv::Mat dimmed(const cv::Mat& bgr, double k) {
  cv::Mat out;
  bgr.convertTo(out, -1, k, 0);
  return out;
}

// Skin of an annotated face: inside the jaw + brow outline, without eyes, brows and mouth.
cv::Mat faceSkin(const cv::Size& size, const std::vector<cv::Point2f>& ibug) {
  auto hull = [&](int from, int to) {  // iBUG 1-based, inclusive
    std::vector<cv::Point> pts, h;
    for (int i = from; i <= to; ++i) pts.emplace_back(cvRound(ibug[i - 1].x), cvRound(ibug[i - 1].y));
    cv::convexHull(pts, h);
    return h;
  };
  cv::Mat m = cv::Mat::zeros(size, CV_8U);
  std::vector<cv::Point> outline = hull(1, 27);
  cv::fillConvexPoly(m, outline, 255);
  cv::erode(m, m, cv::Mat());
  for (auto [a, b] : {std::pair{18, 22}, {23, 27}, {37, 42}, {43, 48}, {49, 60}}) {
    cv::Mat hole = cv::Mat::zeros(size, CV_8U);
    cv::fillConvexPoly(hole, hull(a, b), 255);
    cv::dilate(hole, hole, cv::Mat(), cv::Point(-1, -1), 2);
    m.setTo(0, hole);
  }
  return m;
}

TEST(SkinModel, ShippedFileIsWhatTheDocumentedTrainingProduces) {
  const SkinModel trained = trainSkinModel({astronautTrainingPhoto()});
  EXPECT_LT(cv::norm(trained.probability(), shippedModel().probability(), cv::NORM_INF), 1e-5);
}

TEST(SkinModel, SaveLoadRoundTripAndMissingFile) {
  const auto file = std::filesystem::temp_directory_path() / "fc_skin_model_test.yml";
  shippedModel().save(file);
  EXPECT_EQ(cv::norm(SkinModel::load(file).probability(), shippedModel().probability(), cv::NORM_INF), 0.0);
  std::filesystem::remove(file);
  EXPECT_THROW(SkinModel::load(file), DetectError);
}

TEST(SkinModel, SeparatesTheLabelledAstronautPixels) {
  const LabelledFacePhoto a = astronautTrainingPhoto();
  const cv::Mat d = skinDecision(shippedModel(), a.bgr);
  const double recall = fractionOn(d, a.skinLabels == 255), falseRate = fractionOn(d, a.skinLabels == 128);
  RecordProperty("recall", std::to_string(recall));
  RecordProperty("false_rate", std::to_string(falseRate));
  EXPECT_GT(recall, 0.85);
  EXPECT_LT(falseRate, 0.10);  // the orange suit and the beige wall are close to skin
}

TEST(SkinModel, TooDarkPixelsAreNeverSkin) {
  const cv::Mat dark(8, 8, CV_8UC3, cv::Scalar(8, 10, 20));  // skin-like hue, nearly black
  EXPECT_EQ(cv::countNonZero(shippedModel().backProject(dark)), 0);
}

// The "show it": under dimmer light the fixed YCrCb box loses the skin of people the
// model has never seen, the rg-chromaticity histogram keeps it.
TEST(SkinModel, SurvivesDimLightBetterThanFixedYCrCbOnUnseenFaces) {
  const auto xml = test::dlibDir() / "testing_with_face_landmarks.xml";
  FC_REQUIRE_FILE(xml);
  const std::vector<double> light = {1.0, 0.5, 0.3, 0.2};
  std::vector<double> hist(light.size(), 0), ycr(light.size(), 0);
  int n = 0;
  for (const auto& img : readDlibLandmarksXml(xml)) {
    const cv::Mat bgr = cv::imread(img.file.string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(bgr.empty()) << img.file;
    cv::Mat skin = cv::Mat::zeros(bgr.size(), CV_8U);
    for (const auto& f : img.faces)
      if (f.ibug.size() == 68) skin |= faceSkin(bgr.size(), f.ibug);
    for (size_t i = 0; i < light.size(); ++i) {
      const cv::Mat dim = dimmed(bgr, light[i]);
      hist[i] += fractionOn(skinDecision(shippedModel(), dim), skin);
      ycr[i] += fractionOn(fixedYCrCbSkinMask(dim), skin);
    }
    ++n;
  }
  for (size_t i = 0; i < light.size(); ++i) {
    hist[i] /= n, ycr[i] /= n;
    std::cout << "skin recall on dlib test faces at " << 100 * light[i] << "% light: histogram " << hist[i]
              << ", fixed YCrCb " << ycr[i] << "\n";
  }
  EXPECT_GT(hist[0], 0.5);  // one person's skin still covers most other people's
  // At 20% light: the histogram keeps most of what it found in full light; the YCrCb box,
  // whose Cr/Cb offsets shrink with the light, loses most of it and falls behind.
  EXPECT_GT(hist[3], 0.8 * hist[0]);
  EXPECT_LT(ycr[3], 0.6 * ycr[0]);
  EXPECT_GT(hist[3], ycr[3]);
}

TEST(SkinModel, PhotosWithoutPeopleAreMostlyNotSkin) {
  FC_REQUIRE_FILE(test::kphotoalbumDir() / "sunset.jpg");
  for (const char* name : {"grand_canyon_3.jpg", "sunset.jpg", "snow.jpg", "skagen.jpg", "skagen_2.jpg"}) {
    const cv::Mat bgr = cv::imread((test::kphotoalbumDir() / name).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(bgr.empty()) << name;
    const double f = cv::countNonZero(skinDecision(shippedModel(), bgr)) / double(bgr.total());
    std::cout << name << ": skin fraction " << f << "\n";
    EXPECT_LT(f, 0.25) << name;
  }
}

TEST(SkinRegions, TheAstronautFaceIsACandidateRegion) {
  const LabelledFacePhoto a = astronautTrainingPhoto();
  const auto regions = findSkinRegions(a.bgr, shippedModel());
  ASSERT_FALSE(regions.empty());
  // Some region contains the face box's centre.
  const cv::Point c(int(a.faceBox.x + a.faceBox.width / 2), int(a.faceBox.y + a.faceBox.height / 2));
  bool found = false;
  for (const auto& r : regions) found |= r.box.contains(c);
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace fc
