// The kphotoalbum demo: a real person talking to a 160×120 webcam for 68 frames.
#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>

#include "core/detect/face_detector.h"
#include "core/detect/feature_point_init.h"
#include "tests/detect/detect_test_data.h"

namespace fc {
namespace {

TEST(WebcamVideo, FaceFoundInEveryFrameWithSteadyPoints) {
  const auto file = test::kphotoalbumDir() / "movie.avi";
  FC_REQUIRE_FILE(file);
  cv::VideoCapture cap(file.string());
  ASSERT_TRUE(cap.isOpened()) << "OpenCV cannot decode " << file;
  auto det = makeFaceDetector();
  int frames = 0, found = 0;
  std::vector<cv::Point2f> previous;
  std::vector<double> jumps;
  for (cv::Mat frame; cap.read(frame); ++frames) {
    const auto faces = det->detect(frame);
    if (faces.empty()) continue;
    ++found;
    const auto fp = initFeaturePoints(frame, faces.front());
    for (const auto& p : fp.points) EXPECT_TRUE(cv::Rect2f(0, 0, frame.cols, frame.rows).contains(p));
    if (!previous.empty()) {
      double s = 0;
      for (int k = 0; k < kMajorFeatureCount; ++k) s += cv::norm(fp.points[k] - previous[k]);
      jumps.push_back(s / kMajorFeatureCount / interOcularDistance(fp.points));
    }
    previous = fp.points;
  }
  EXPECT_EQ(frames, 68);
  EXPECT_EQ(found, frames);
  // Re-detection from scratch each frame: points jump, but not by a part's size. (Tracking
  // with optical flow, core/track, is what makes them steady.)
  std::sort(jumps.begin(), jumps.end());
  ASSERT_FALSE(jumps.empty());
  const double median = jumps[jumps.size() / 2];
  std::cout << "median frame-to-frame point jump / IOD: " << median << "\n";
  // Measured 3.0 % with the landmark network (4.4 % with the geometric stages); bound
  // tightened from 0.15 when the network became the default.
  EXPECT_LT(median, 0.06);
}

}  // namespace
}  // namespace fc
