// BlazeFace through OpenCV DNN: the model loads, the anchor decoding puts the box and the 6
// keypoints on the astronaut's face (checked against the avatar's own landmark positions,
// not against another detector), and images without faces stay empty.
#include <gtest/gtest.h>

#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/detect/blazeface_detector.h"
#include "core/detect/face_model_training.h"
#include "tests/detect/detect_test_data.h"

namespace fc {
namespace {

cv::Mat astronaut() {
  cv::Mat m = cv::imread(test::astronautPhoto().string(), cv::IMREAD_COLOR);
  EXPECT_FALSE(m.empty());
  return m;
}

// Eye centres, nose tip and mouth centre of the astronaut from the avatar's feature points
// (astronautTrainingPhoto: the mesh's texture coordinates are photo positions).
struct AstronautTruth {
  cv::Point2f eyeRight, eyeLeft, mouth;
  float iod;
};
AstronautTruth astronautTruth() {
  const auto p = astronautTrainingPhoto().feature;
  AstronautTruth t;
  t.eyeRight = (p[4] + p[5]) * 0.5f;
  t.eyeLeft = (p[6] + p[7]) * 0.5f;
  t.mouth = (p[8] + p[10]) * 0.5f;
  t.iod = float(cv::norm(p[4] - p[7]));
  return t;
}

TEST(BlazeFace, DecodesTheAstronautsBoxAndKeypoints) {
  BlazeFaceDetector det;
  const cv::Mat img = astronaut();
  const auto faces = det.detect(img);
  ASSERT_EQ(faces.size(), 1u);
  const auto& f = faces.front();
  ASSERT_EQ(f.keypoints.size(), size_t(kBfKeypointCount));
  const auto t = astronautTruth();
  // Within a fifth of the eye distance: a wrong anchor grid, cell order or axis swap puts
  // them a cell (8–16 input px, i.e. most of an eye distance here) or more away.
  EXPECT_LT(cv::norm(f.keypoints[kBfRightEye] - t.eyeRight), 0.2 * t.iod) << f.keypoints[kBfRightEye];
  EXPECT_LT(cv::norm(f.keypoints[kBfLeftEye] - t.eyeLeft), 0.2 * t.iod) << f.keypoints[kBfLeftEye];
  EXPECT_LT(cv::norm(f.keypoints[kBfMouthCentre] - t.mouth), 0.25 * t.iod) << f.keypoints[kBfMouthCentre];
  // Subject's right eye on the image's left; nose between the eyes and the mouth.
  EXPECT_LT(f.keypoints[kBfRightEye].x, f.keypoints[kBfLeftEye].x);
  EXPECT_GT(f.keypoints[kBfNoseTip].y, f.keypoints[kBfRightEye].y);
  EXPECT_LT(f.keypoints[kBfNoseTip].y, f.keypoints[kBfMouthCentre].y);
  EXPECT_TRUE(f.box.contains(f.keypoints[kBfNoseTip]));
  EXPECT_GT(f.score, 0.6f);
  EXPECT_LE(f.score, 1.f);
}

TEST(BlazeFace, OneWindowDecodesInInputPixels) {
  // The whole photo as one window: the raw decoded face must land where the astronaut's face
  // is in the 128-px input, with a score that passes, and nowhere else.
  BlazeFaceDetector det;
  const cv::Mat img = astronaut();
  const cv::Rect whole(0, 0, img.cols, img.rows);
  ASSERT_EQ(img.cols, img.rows);
  const auto raw = det.runWindow(img, whole);
  ASSERT_FALSE(raw.empty());
  const auto t = astronautTruth();
  const float k = 128.f / float(img.cols);
  for (const auto& d : raw) {
    EXPECT_LT(cv::norm(d.keypoints[kBfRightEye] - t.eyeRight * k), 0.3 * t.iod * k);
    EXPECT_GT(d.size.width, 0.8f * t.iod * k);  // a face is wider than its eye distance
    EXPECT_LT(d.size.width, 3.f * t.iod * k);
  }
}

TEST(BlazeFace, FindsTheMirroredAstronautWithMirroredKeypoints) {
  BlazeFaceDetector det;
  cv::Mat mirrored;
  cv::flip(astronaut(), mirrored, 1);
  const auto faces = det.detect(mirrored);
  ASSERT_FALSE(faces.empty());
  const auto t = astronautTruth();
  const float w = float(mirrored.cols - 1);
  // The subject's right eye of the mirrored face is the original left eye, mirrored.
  EXPECT_LT(cv::norm(faces[0].keypoints[kBfRightEye] - cv::Point2f(w - t.eyeLeft.x, t.eyeLeft.y)), 0.2 * t.iod);
}

TEST(BlazeFace, WindowsCoverTheImageDownToTheSmallestFace) {
  BlazeFaceDetector det;
  det.minFaceFraction = 0.1;
  const auto wins = det.windows({640, 480});
  ASSERT_GE(wins.size(), 2u);
  EXPECT_EQ(wins.front().height, 480);  // level 0: windows as large as the shorter side
  int smallest = 640;
  for (const auto& w : wins) {
    EXPECT_EQ(w.width, w.height);
    smallest = std::min(smallest, w.width);
  }
  // A 48-px face (10 % of 480) must fill at least 13 % of the smallest window (what the
  // model needs, measured), and the levels must not go further down than that.
  EXPECT_LE(smallest * 0.13, 48 + 1);
  EXPECT_GE(smallest * 0.13, 48 * 0.6);
  for (const auto& w : wins) EXPECT_TRUE((w & cv::Rect(0, 0, 640, 480)) == w) << w;
  // Every point of the frame is inside some smallest window.
  for (int y = 0; y < 480; y += 20)
    for (int x = 0; x < 640; x += 20) {
      bool covered = false;
      for (const auto& w : wins) covered |= w.width == smallest && w.contains({x, y});
      EXPECT_TRUE(covered) << x << "," << y;
    }
}

TEST(BlazeFace, OneLetterboxedWindowWhenTheSmallestFaceFillsEnoughOfIt) {
  BlazeFaceDetector det;
  det.largeFacesFirst = false;  // the windows as they are
  det.minFaceFraction = 0.13;  // 62 px of 480: 0.1 of a 640-px letterbox, too small for it
  EXPECT_EQ(det.windows({640, 480}).size(), 2u);
  det.minFaceFraction = 0.18;  // 86 px: 0.135 of the letterbox
  const auto wins = det.windows({640, 480});
  ASSERT_EQ(wins.size(), 1u);
  EXPECT_EQ(wins[0], cv::Rect(0, -80, 640, 640));  // centred, grey bands above and below
  EXPECT_EQ(det.windows({480, 640}).front(), cv::Rect(-80, 0, 640, 640));

  // On a 4:3 frame with the astronaut's face (~90 px box), the one window finds the face the
  // two square windows find: the same box to a tenth of its width, and after re-framing
  // (the same pass for both) the same keypoints to a tenth of the eye distance. Without
  // re-framing the letterbox's keypoints are up to a third of the eye distance off (a face
  // of 14 % of the window): the landmark network needs only the box.
  cv::Mat frame(480, 640, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::Mat scaled;
  cv::resize(astronaut(), scaled, cv::Size(480, 480), 0, 0, cv::INTER_AREA);
  scaled.copyTo(frame(cv::Rect(80, 0, 480, 480)));
  for (const bool reFrame : {false, true}) {
    det.refineKeypoints = reFrame;
    det.minFaceFraction = 0.18;
    const auto one = det.detect(frame);
    det.minFaceFraction = 0.13;
    const auto two = det.detect(frame);
    ASSERT_EQ(one.size(), 1u);
    ASSERT_EQ(two.size(), 1u);
    const cv::Point2f c1 = (one[0].box.tl() + one[0].box.br()) * 0.5f, c2 = (two[0].box.tl() + two[0].box.br()) * 0.5f;
    EXPECT_LT(cv::norm(c1 - c2), 0.1 * two[0].box.width);
    EXPECT_NEAR(one[0].box.width, two[0].box.width, 0.1 * two[0].box.width);
    if (!reFrame) continue;
    const float iod = float(cv::norm(two[0].keypoints[kBfRightEye] - two[0].keypoints[kBfLeftEye]));
    for (int k = 0; k < kBfKeypointCount; ++k)
      EXPECT_LT(cv::norm(one[0].keypoints[k] - two[0].keypoints[k]), 0.1 * iod) << "keypoint " << k;
  }
}

// The astronaut photo scaled to side × side on a mid-grey 640×480 frame at (x, y).
cv::Mat astronautOnFrame(int side, int x, int y) {
  cv::Mat frame(480, 640, CV_8UC3, cv::Scalar(128, 128, 128)), scaled;
  cv::resize(astronaut(), scaled, cv::Size(side, side), 0, 0, cv::INTER_AREA);
  scaled.copyTo(frame(cv::Rect(x, y, side, side)));
  return frame;
}

TEST(BlazeFace, LargeFacesFirstTriesTheLetterboxAloneBeforeTheWindows) {
  BlazeFaceDetector det;
  ASSERT_TRUE(det.largeFacesFirst);  // the default
  BlazeFaceDetector letterbox, windows;
  letterbox.minFaceFraction = 0.18;  // the one letterboxed window only
  windows.largeFacesFirst = false;   // the two windows of the shorter side
  auto sameFaces = [](const std::vector<FaceCandidate>& a, const std::vector<FaceCandidate>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
      if (cv::norm(a[i].box.tl() - b[i].box.tl()) > 1e-3 || std::abs(a[i].box.width - b[i].box.width) > 1e-3) return false;
    return true;
  };
  // A webcam-sized face (box ≈ 90 px of 480): the letterbox finds it, so that is the answer.
  const cv::Mat large = astronautOnFrame(480, 80, 0);
  const auto found = det.detect(large);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_TRUE(sameFaces(found, letterbox.detect(large)));
  // A face of 14 % of the shorter side (≈ 67 px), under what the letterbox finds: the
  // windows' search still runs, with their answer.
  const cv::Mat small = astronautOnFrame(340, 150, 70);
  EXPECT_TRUE(letterbox.detect(small).empty());
  const auto fromWindows = windows.detect(small);
  ASSERT_EQ(fromWindows.size(), 1u);
  EXPECT_TRUE(sameFaces(det.detect(small), fromWindows));
}

TEST(BlazeFace, DetectNearFindsTheFaceAgainWithReFramedKeypointsInOnePass) {
  BlazeFaceDetector det;
  det.refineKeypoints = true;  // detect() re-frames too, for the comparison
  const cv::Mat img = astronaut();
  const auto faces = det.detect(img);  // re-framed keypoints
  ASSERT_EQ(faces.size(), 1u);
  const FaceCandidate& f = faces[0];
  const float iod = float(cv::norm(f.keypoints[kBfRightEye] - f.keypoints[kBfLeftEye]));
  // From its own box: re-framing's window, so re-framing's keypoints.
  auto again = det.detectNear(img, f.box);
  ASSERT_EQ(again.size(), 1u);
  for (int k = 0; k < kBfKeypointCount; ++k) EXPECT_LT(cv::norm(again[0].keypoints[k] - f.keypoints[k]), 0.01 * iod);
  EXPECT_NEAR(again[0].box.width, f.box.width, 0.1 * f.box.width);
  // The face moved by a fifth of the box since: still found, where it is now.
  const cv::Point2f shift(0.2f * f.box.width, -0.1f * f.box.width);
  cv::Mat moved;
  cv::warpAffine(img, moved, cv::Matx23d(1, 0, shift.x, 0, 1, shift.y), img.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  again = det.detectNear(moved, f.box);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_LT(cv::norm(again[0].keypoints[kBfNoseTip] - f.keypoints[kBfNoseTip] - shift), 0.15 * iod);
  // Nothing there: empty, not the nearest face-like blob.
  EXPECT_TRUE(det.detectNear(cv::Mat(img.size(), CV_8UC3, cv::Scalar(90, 120, 170)), f.box).empty());
  EXPECT_TRUE(det.detectNear(img, cv::Rect2f()).empty());
}

TEST(BlazeFace, FindsNoFaceInUniformNoiseOrSceneryImages) {
  BlazeFaceDetector det;
  EXPECT_TRUE(det.detect(cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 120, 170))).empty());
  cv::Mat noise(480, 640, CV_8UC3);
  cv::randu(noise, 0, 255);
  EXPECT_TRUE(det.detect(noise).empty());
  const char* scenery[] = {"grand_canyon_3.jpg", "sunset.jpg", "snow.jpg", "skagen.jpg", "skagen_2.jpg"};
  FC_REQUIRE_FILE(test::kphotoalbumDir() / "sunset.jpg");
  for (const char* name : scenery) {
    const cv::Mat bgr = cv::imread((test::kphotoalbumDir() / name).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(bgr.empty()) << name;
    EXPECT_TRUE(det.detect(bgr).empty()) << name;
  }
}

TEST(BlazeFace, MissingOrBrokenModelIsATypedError) {
  EXPECT_THROW(BlazeFaceDetector("/nonexistent/blazeface.onnx"), DetectError);
  const auto junk = std::filesystem::temp_directory_path() / "fc_not_a_model.onnx";
  { std::ofstream(junk) << "not an onnx file"; }
  EXPECT_THROW(BlazeFaceDetector{junk}, DetectError);
  std::filesystem::remove(junk);
}

TEST(BlazeFace, FindsTheAstronautInGreyAndBgraCopies) {
  BlazeFaceDetector det;
  cv::Mat grey, bgra;
  cv::cvtColor(astronaut(), grey, cv::COLOR_BGR2GRAY);
  cv::cvtColor(astronaut(), bgra, cv::COLOR_BGR2BGRA);
  const auto t = astronautTruth();
  for (const cv::Mat& img : {grey, bgra}) {
    const auto faces = det.detect(img);
    ASSERT_FALSE(faces.empty()) << img.channels() << " channels";
    EXPECT_LT(cv::norm(faces[0].keypoints[kBfLeftEye] - t.eyeLeft), 0.25 * t.iod) << img.channels() << " channels";
  }
}

TEST(BlazeFace, RejectsInputsThatAreNotImages) {
  BlazeFaceDetector det;
  EXPECT_THROW(det.detect(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(det.detect(cv::Mat(40, 40, CV_32FC3, cv::Scalar(0.5))), std::invalid_argument);
}

}  // namespace
}  // namespace fc
