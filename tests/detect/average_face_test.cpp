// The PCA average face: faces reconstruct well, backgrounds do not, and the shipped file is
// what the documented training gives.
#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/detect/average_face.h"
#include "core/detect/dlib_landmarks_xml.h"
#include "core/detect/face_model_training.h"
#include "core/detect/image_utils.h"
#include "tests/detect/detect_test_data.h"

namespace fc {
namespace {

const AverageFace& shippedFace() {
  static const AverageFace f = AverageFace::load(detectResourceDir() / "average_face.yml");
  return f;
}

TEST(AverageFace, ShippedFileIsWhatTheDocumentedTrainingProduces) {
  const AverageFace trained = trainAverageFace(astronautTrainingPhoto());
  EXPECT_EQ(trained.components(), shippedFace().components());
  EXPECT_LT(cv::norm(trained.mean(), shippedFace().mean(), cv::NORM_INF), 1e-5);
  EXPECT_NEAR(trained.rejectThreshold, shippedFace().rejectThreshold, 1e-6);
}

TEST(AverageFace, FlatWindowsAreNotFaces) {
  const cv::Mat flat(40, 40, CV_8U, cv::Scalar(128));
  EXPECT_TRUE(AverageFace::normalisedPatch(flat).empty());
  EXPECT_TRUE(std::isinf(shippedFace().windowError(flat)));
}

TEST(AverageFace, NormalisedPatchIgnoresBrightnessAndContrast) {
  const LabelledFacePhoto a = astronautTrainingPhoto();
  const cv::Mat grey = detail::toGrey(a.bgr)(cv::Rect(a.faceBox));
  cv::Mat dim;
  grey.convertTo(dim, -1, 0.5, 20);
  EXPECT_NEAR(shippedFace().windowError(grey), shippedFace().windowError(dim), 0.05);
}

TEST(AverageFace, RejectsAnImageWithoutFacesEverywhere) {
  // Random windows of scenery: only a few may pass (the threshold passes 2% of the
  // astronaut's own background).
  FC_REQUIRE_FILE(test::kphotoalbumDir() / "snow.jpg");
  std::mt19937 rng(7);
  int passed = 0, total = 0;
  for (const char* name : {"grand_canyon_3.jpg", "sunset.jpg", "snow.jpg", "skagen.jpg", "skagen_2.jpg"}) {
    const cv::Mat grey = cv::imread((test::kphotoalbumDir() / name).string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(grey.empty());
    std::uniform_int_distribution<int> side(30, 200);
    for (int i = 0; i < 200; ++i) {
      const int s = side(rng);
      const cv::Rect r(std::uniform_int_distribution<int>(0, grey.cols - s)(rng),
                       std::uniform_int_distribution<int>(0, grey.rows - s)(rng), s, s);
      passed += shippedFace().windowError(grey(r)) < shippedFace().rejectThreshold;
      ++total;
    }
  }
  std::cout << "scenery windows passing as faces: " << passed << "/" << total << "\n";
  EXPECT_LT(passed, total * 12 / 100);  // measured 9.9%
}

TEST(AverageFace, OtherPeoplesFacesReconstructBetterThanTheirBackground) {
  const auto xml = test::dlibDir() / "testing_with_face_landmarks.xml";
  FC_REQUIRE_FILE(xml);
  double faceErr = 0, bgErr = 0;
  int nf = 0, nb = 0;
  std::mt19937 rng(3);
  for (const auto& img : readDlibLandmarksXml(xml)) {
    const cv::Mat grey = cv::imread(img.file.string(), cv::IMREAD_GRAYSCALE);
    for (const auto& f : img.faces) {
      // dlib's box is tighter than the cascade's the face was trained on: widen it by 1.25.
      const cv::Point2f c(f.box.x + f.box.width / 2.f, f.box.y + f.box.height / 2.f);
      const float s = 1.25f * f.box.width;
      const cv::Rect r = cv::Rect(int(c.x - s / 2), int(c.y - s / 2), int(s), int(s)) & cv::Rect(0, 0, grey.cols, grey.rows);
      faceErr += shippedFace().windowError(grey(r));
      ++nf;
      for (int k = 0; k < 4; ++k) {
        const int side = r.width;
        const cv::Rect b(std::uniform_int_distribution<int>(0, grey.cols - side)(rng),
                         std::uniform_int_distribution<int>(0, grey.rows - side)(rng), side, side);
        bool onFace = false;
        for (const auto& g : img.faces) onFace |= (b & g.box).area() > 0;
        if (onFace) continue;
        const double e = shippedFace().windowError(grey(b));
        if (std::isfinite(e)) bgErr += e, ++nb;
      }
    }
  }
  faceErr /= nf, bgErr /= nb;
  std::cout << "mean reconstruction error: faces " << faceErr << ", background " << bgErr << "\n";
  EXPECT_LT(faceErr, bgErr);
}

}  // namespace
}  // namespace fc
