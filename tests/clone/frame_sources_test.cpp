// Frame sources: an image folder in name order, the real kphotoalbum video end to end, and
// the clear errors for what cannot be opened (the "camera not found on Linux" complaint).
#include "core/clone/image_sequence_source.h"
#include "core/clone/video_frame_source.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace fc {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("fc_clone_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(ImageSequenceSource, ReadsImagesInNameOrderAndIgnoresOtherFiles) {
  const fs::path d = freshDir("seq");
  for (int i : {2, 0, 1}) {
    cv::Mat m(20, 30, CV_8UC3, cv::Scalar(i * 50, 0, 0));
    cv::imwrite((d / ("frame_" + std::to_string(i) + ".png")).string(), m);
  }
  std::ofstream(d / "notes.txt") << "not an image";
  ImageSequenceSource s(d, 10);
  EXPECT_EQ(s.frameCount(), 3);
  for (int i = 0; i < 3; ++i) {
    auto f = s.next();
    ASSERT_TRUE(f);
    EXPECT_EQ(f->index, i);
    EXPECT_DOUBLE_EQ(f->timeSec, i / 10.0);
    EXPECT_EQ(f->image.type(), CV_8UC3);
    EXPECT_EQ(f->image.at<cv::Vec3b>(0, 0)[0], i * 50);  // frame_i in order
  }
  EXPECT_FALSE(s.next());
  fs::remove_all(d);
}

TEST(ImageSequenceSource, EmptyOrMissingFolderIsAClearError) {
  const fs::path d = freshDir("empty");
  EXPECT_THROW(ImageSequenceSource{d}, FrameSourceError);
  EXPECT_THROW(ImageSequenceSource{d / "nope"}, FrameSourceError);
  fs::remove_all(d);
}

TEST(VideoFileSource, DecodesTheRealDemoMovieEndToEnd) {
  const fs::path movie = fs::path(FC_TEST_DATA_DIR) / "external/kphotoalbum/movie.avi";
  ASSERT_TRUE(fs::exists(movie)) << movie;
  VideoFileSource s(movie);
  EXPECT_FALSE(s.live());
  int n = 0;
  while (auto f = s.next()) {
    EXPECT_EQ(f->index, n);
    EXPECT_EQ(f->image.cols, 160);
    EXPECT_EQ(f->image.rows, 120);
    ++n;
  }
  EXPECT_EQ(n, 68);
}

TEST(VideoFileSource, MissingFileSaysSo) {
  try {
    VideoFileSource s("/nonexistent/video.avi");
    FAIL();
  } catch (const FrameSourceError& e) {
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos);
  }
}

TEST(CameraSource, AbsentDeviceSaysNoCameraAndSuggestsAFile) {
  try {
    CameraSource s(987);
    FAIL() << "opened /dev/video987";
  } catch (const FrameSourceError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("no camera", 0), 0u) << m;
    EXPECT_NE(m.find("video file"), std::string::npos) << m;
  }
}

TEST(MemoryFrameSource, LoopsAndCarriesTruePoses) {
  std::vector<cv::Mat> frames{cv::Mat(4, 4, CV_8UC3, cv::Scalar(1)), cv::Mat(4, 4, CV_8UC3, cv::Scalar(2))};
  std::vector<HeadPose> poses(2);
  poses[1].translation.x() = 5;
  MemoryFrameSource s(frames, 30, 2, poses);
  EXPECT_EQ(s.frameCount(), 4);
  std::vector<double> xs;
  while (auto f = s.next()) xs.push_back(f->truePose->translation.x());
  EXPECT_EQ(xs, (std::vector<double>{0, 5, 0, 5}));
}

}  // namespace
}  // namespace fc
