// Sources that go wrong part-way (issue 9): a camera that fails or hangs after N frames,
// zero-size frames, a resolution change, a truncated video file. The pipeline must report
// what happened, stop (or keep waiting) cleanly, and deliver every frame captured before
// the fault, so what a consumer wrote up to there is complete.
#include "core/clone/clone_pipeline.h"
#include "core/clone/image_sequence_source.h"
#include "core/clone/video_frame_source.h"
#include "tests/clone/drawn_face_fixture.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

namespace fc {
namespace {

using test::DrawnFace;
namespace fs = std::filesystem;

enum class Fault { Throw, Block };

// A camera stand-in: delivers its frames, then after `goodFrames` either throws (the device
// vanished) or blocks in next() until interrupted (the device stopped sending).
class FaultySource : public FrameSource {
 public:
  FaultySource(std::vector<cv::Mat> frames, std::vector<HeadPose> poses, int goodFrames, Fault fault)
      : frames_(std::move(frames)), poses_(std::move(poses)), good_(goodFrames), fault_(fault) {}
  std::optional<SourceFrame> next() override {
    if (next_ >= good_) {
      if (fault_ == Fault::Throw) throw FrameSourceError("camera stopped delivering frames (test double)");
      std::unique_lock<std::mutex> lock(m_);
      blocked_ = true;
      cv_.notify_all();
      cv_.wait(lock, [&] { return interrupted_; });
      return std::nullopt;
    }
    SourceFrame f;
    f.index = next_;
    f.image = frames_[size_t(next_) % frames_.size()];
    f.truePose = poses_[size_t(next_) % poses_.size()];
    f.timeSec = next_ / 30.0;
    ++next_;
    return f;
  }
  void interrupt() override {
    std::lock_guard<std::mutex> lock(m_);
    interrupted_ = true;
    cv_.notify_all();
  }
  bool waitUntilBlocked(std::chrono::milliseconds t) {
    std::unique_lock<std::mutex> lock(m_);
    return cv_.wait_for(lock, t, [&] { return blocked_; });
  }
  bool live() const override { return true; }
  double fps() const override { return 30; }
  int frameCount() const override { return -1; }
  std::string describe() const override { return "faulty camera"; }

 private:
  std::vector<cv::Mat> frames_;
  std::vector<HeadPose> poses_;
  int good_, next_ = 0;
  Fault fault_;
  std::mutex m_;
  std::condition_variable cv_;
  bool blocked_ = false, interrupted_ = false;
};

struct Frames {
  std::vector<cv::Mat> images;
  std::vector<HeadPose> poses;
};

Frames turning(const DrawnFace& fx, int n) {
  Frames f;
  for (int i = 0; i < n; ++i) {
    const HeadPose p = HeadPose::fromEuler({i * 0.5, 0, 0}, fx.start.translation);
    f.images.push_back(fx.draw(fx.restFace, p));
    f.poses.push_back(p);
  }
  return f;
}

std::unique_ptr<ClonePipeline> pipelineFor(const DrawnFace& fx, std::unique_ptr<FrameSource> src) {
  PipelineOptions o;
  o.analyser = fx.truthPoseOptions();
  o.policy = QueuePolicy::Block;  // every captured frame must come out, even from a "camera"
  return std::make_unique<ClonePipeline>(std::move(src), std::make_shared<Retargeter>(fx.rig, fx.mesh),
                                         TrackerFactory{}, fx.initialiser(), o,
                                         std::make_shared<FaceShapePrior>(defaultFaceShapePrior()));
}

// Pulls until the pipeline ends; the timeout is only there so a hang fails instead of waiting.
std::vector<ClonedFrame> drain(ClonePipeline& p) {
  std::vector<ClonedFrame> out;
  while (auto f = p.next(std::chrono::milliseconds(20000))) out.push_back(std::move(*f));
  return out;
}

TEST(SourceFailure, CameraThatFailsAfterNFramesReportsItAndDeliversEveryEarlierFrame) {
  DrawnFace fx;
  const Frames fr = turning(fx, 8);
  const int good = 17;
  auto p = pipelineFor(fx, std::make_unique<FaultySource>(fr.images, fr.poses, good, Fault::Throw));
  p->start();
  const auto got = drain(*p);
  ASSERT_TRUE(p->error());
  EXPECT_NE(p->error()->find("camera stopped delivering frames"), std::string::npos) << *p->error();
  EXPECT_NE(p->error()->find("capture"), std::string::npos) << "the message names the stage";
  EXPECT_TRUE(p->finished());
  ASSERT_EQ(int(got.size()), good);
  for (int i = 0; i < good; ++i) {
    EXPECT_EQ(got[size_t(i)].index, i);
    EXPECT_EQ(got[size_t(i)].positions.rows(), fx.mesh.vertexCount()) << "frame " << i << " is incomplete";
    EXPECT_NE(got[size_t(i)].status, CloneStatus::Searching);
  }
  p->stop();
  EXPECT_FALSE(p->running());
}

TEST(SourceFailure, CameraThatHangsKeepsThePipelineWaitingAndStopStillReturns) {
  DrawnFace fx;
  const Frames fr = turning(fx, 5);
  auto src = std::make_unique<FaultySource>(fr.images, fr.poses, 5, Fault::Block);
  FaultySource* raw = src.get();
  auto p = pipelineFor(fx, std::move(src));
  p->start();
  for (int i = 0; i < 5; ++i) {
    auto f = p->next(std::chrono::milliseconds(20000));
    ASSERT_TRUE(f);
    EXPECT_EQ(f->index, i);
  }
  ASSERT_TRUE(raw->waitUntilBlocked(std::chrono::milliseconds(20000)));
  // Waiting, not finished and not failed: a live source may just be slow.
  EXPECT_FALSE(p->next(std::chrono::milliseconds(100)));
  EXPECT_TRUE(p->running());
  EXPECT_FALSE(p->finished());
  EXPECT_FALSE(p->error());
  p->stop();  // would never return if stop() did not interrupt the blocked source
  EXPECT_FALSE(p->running());
  EXPECT_EQ(p->stats().captured, 5);
}

// A hung V4L2 read returns after kCameraReadTimeoutMs instead of OpenCV's 10 s: CameraSource
// bounds the backend's select() through its environment setting, keeping a user's own value.
// (No camera here: the bound is set before the device is looked for.)
TEST(SourceFailure, CameraReadsAreBoundedBeforeTheFirstRead) {
  ::unsetenv("OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT");
  EXPECT_THROW(CameraSource(97), FrameSourceError);
  const char* v = std::getenv("OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(std::atoi(v) * 1000, kCameraReadTimeoutMs);
  ::setenv("OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT", "4", 1);
  boundCameraReads();
  EXPECT_STREQ(std::getenv("OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT"), "4");
}

TEST(SourceFailure, ZeroSizeFramesAreSkippedAndCounted) {
  DrawnFace fx;
  const Frames fr = turning(fx, 24);
  std::vector<cv::Mat> images = fr.images;
  std::vector<int> expected;
  int empties = 0;
  for (int i = 0; i < int(images.size()); ++i) {
    if (i % 5 == 3) {
      // Both kinds of zero-size Mat a backend can hand over: default, and rows × 0.
      images[size_t(i)] = (empties++ % 2) ? cv::Mat() : cv::Mat(480, 0, CV_8UC3);
    } else {
      expected.push_back(i);
    }
  }
  ASSERT_GT(empties, 3);
  auto p = pipelineFor(fx, std::make_unique<MemoryFrameSource>(images, 30, 1, fr.poses));
  p->start();
  const auto got = drain(*p);
  EXPECT_FALSE(p->error());
  ASSERT_EQ(got.size(), expected.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i].index, expected[i]);
  EXPECT_EQ(p->stats().emptyFrames, empties);
  EXPECT_EQ(p->stats().captured, long(expected.size()));
}

TEST(SourceFailure, ResolutionChangeMidRunIsAClearError) {
  DrawnFace fx;
  Frames fr = turning(fx, 12);
  cv::resize(fr.images[7], fr.images[7], cv::Size(320, 240));
  auto p = pipelineFor(fx, std::make_unique<MemoryFrameSource>(fr.images, 30, 1, fr.poses));
  p->start();
  const auto got = drain(*p);
  ASSERT_TRUE(p->error());
  EXPECT_NE(p->error()->find("320x240"), std::string::npos) << *p->error();
  EXPECT_NE(p->error()->find("640x480"), std::string::npos) << *p->error();
  EXPECT_EQ(got.size(), 7u);
}

// A real AVI (OpenCV's own MJPEG writer), then the same file cut short.
class TruncatedVideo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fc_truncated_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    full_ = dir_ / "full.avi";
    const Frames fr = turning(fx_, kFrames);
    cv::VideoWriter w(full_.string(), cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30,
                      cv::Size(640, 480));
    ASSERT_TRUE(w.isOpened());
    for (const auto& im : fr.images) w.write(im);
    w.release();
    ASSERT_GT(fs::file_size(full_), 10000u);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path cut(double share, const std::string& name) {
    std::ifstream in(full_, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    bytes.resize(size_t(double(bytes.size()) * share));
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  static constexpr int kFrames = 40;
  DrawnFace fx_;
  fs::path dir_, full_;
};

TEST_F(TruncatedVideo, WholeFileReadsToTheEndWithoutError) {
  VideoFileSource s(full_);
  int n = 0;
  while (auto f = s.next()) {
    EXPECT_EQ(f->image.size(), cv::Size(640, 480));
    ++n;
  }
  EXPECT_EQ(n, kFrames);
}

TEST_F(TruncatedVideo, CutFileIsReportedAsTruncatedAfterItsCompleteFrames) {
  for (double share : {0.3, 0.6, 0.9}) {
    SCOPED_TRACE(share);
    const fs::path p = cut(share, "cut" + std::to_string(int(share * 100)) + ".avi");
    // Either the container cannot even be opened (a clear FrameSourceError), or the frames
    // before the cut come out and the end is reported as truncation.
    std::unique_ptr<VideoFileSource> s;
    try {
      s = std::make_unique<VideoFileSource>(p);
    } catch (const FrameSourceError& e) {
      SUCCEED() << "refused at open: " << e.what();
      continue;
    }
    int n = 0;
    std::string error;
    try {
      while (auto f = s->next()) {
        EXPECT_EQ(f->image.size(), cv::Size(640, 480));
        ++n;
      }
    } catch (const FrameSourceError& e) {
      error = e.what();
    }
    EXPECT_LT(n, kFrames);
    EXPECT_NE(error.find("truncated"), std::string::npos) << "ended quietly after " << n << " frames";
  }
}

TEST_F(TruncatedVideo, PipelineOnACutFileReportsTheCutAndDeliversTheFramesBeforeIt) {
  const fs::path p = cut(0.6, "cut.avi");
  DrawnFace& fx = fx_;
  PipelineOptions o;
  // No truth poses in a video file: the real tracker runs, initialised at the fixture's box.
  auto pl = std::make_unique<ClonePipeline>(std::make_unique<VideoFileSource>(p),
                                            std::make_shared<Retargeter>(fx.rig, fx.mesh), namedTracker("chm"),
                                            fx.initialiser(), o,
                                            std::make_shared<FaceShapePrior>(defaultFaceShapePrior()));
  pl->start();
  const auto got = drain(*pl);
  ASSERT_TRUE(pl->error());
  EXPECT_NE(pl->error()->find("truncated"), std::string::npos) << *pl->error();
  EXPECT_GT(got.size(), 5u);
  EXPECT_LT(got.size(), size_t(kFrames));
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].index, int(i));
    EXPECT_EQ(got[i].positions.rows(), fx.mesh.vertexCount());
  }
}

// Matroska counts no frames: OpenCV's count for it is duration × rate, an estimate that a
// variable frame rate (or a muxer's rounding) puts above the real number. Such a file must
// read to its end without a "truncated" error. Simulated exactly: an intact MKV from
// OpenCV's FFmpeg writer with its Duration element doubled.

// Doubles the big-endian floating-point number (Real, stored as the same-size Bits) at v.
template <typename Real, typename Bits>
void doubleBigEndian(char* v) {
  Bits u = 0;
  for (size_t k = 0; k < sizeof(Bits); ++k) u = Bits(u << 8) | static_cast<unsigned char>(v[k]);
  Real x;
  std::memcpy(&x, &u, sizeof x);
  x *= 2;
  std::memcpy(&u, &x, sizeof u);
  for (size_t k = sizeof(Bits); k-- > 0; u >>= 8) v[k] = char(u & 0xff);
}
TEST(SourceFailure, MatroskaWhoseCountIsAnOverestimateEndsWithoutError) {
  const fs::path dir = fs::temp_directory_path() / ("fc_mkv_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path mkv = dir / "clip.mkv";
  constexpr int kFrames = 40;
  {
    cv::VideoWriter w(mkv.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, cv::Size(160, 120));
    if (!w.isOpened()) GTEST_SKIP() << "no FFmpeg Matroska writer in this OpenCV";
    for (int i = 0; i < kFrames; ++i) {
      cv::Mat im(120, 160, CV_8UC3, cv::Scalar(40, 80, 120));
      cv::circle(im, {20 + 3 * i, 60}, 12, cv::Scalar(250, 250, 250), -1);
      w.write(im);
    }
  }
  std::string bytes;
  {
    std::ifstream in(mkv, std::ios::binary);
    bytes.assign((std::istreambuf_iterator<char>(in)), {});
  }
  // Segment Info's Duration: EBML id 0x4489, then a one-byte size (0x84 float, 0x88 double), big-endian.
  size_t at = bytes.find("\x44\x89");
  ASSERT_NE(at, std::string::npos) << "no Duration element";
  const unsigned char size = static_cast<unsigned char>(bytes[at + 2]);
  ASSERT_TRUE(size == 0x84 || size == 0x88) << int(size);
  char* v = &bytes[at + 3];
  if (size == 0x88)
    doubleBigEndian<double, uint64_t>(v);
  else
    doubleBigEndian<float, uint32_t>(v);
  const fs::path longer = dir / "longer.mkv";
  std::ofstream(longer, std::ios::binary) << bytes;

  VideoFileSource s(longer);
  ASSERT_GT(s.frameCount(), kFrames + 10) << "the doubled duration should inflate OpenCV's estimate";
  int n = 0;
  EXPECT_NO_THROW({
    while (s.next()) ++n;
  });
  EXPECT_EQ(n, kFrames);

  // The intact file reads to its end too, and a cut one ends without a crash.
  VideoFileSource whole(mkv);
  n = 0;
  EXPECT_NO_THROW({
    while (whole.next()) ++n;
  });
  EXPECT_EQ(n, kFrames);
  std::ofstream(dir / "cut.mkv", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  try {
    VideoFileSource cut(dir / "cut.mkv");
    n = 0;
    while (cut.next()) ++n;
    EXPECT_LT(n, kFrames);
  } catch (const FrameSourceError& e) {
    SUCCEED() << e.what();
  }
  fs::remove_all(dir);
}

TEST(SourceFailure, EmptyAndGarbageVideoFilesAreRefusedAtOpen) {
  const fs::path dir = fs::temp_directory_path() / ("fc_badvideo_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "empty.avi").close();
  std::ofstream(dir / "garbage.avi", std::ios::binary) << std::string(4096, '\x5a');
  for (const char* name : {"empty.avi", "garbage.avi"}) {
    SCOPED_TRACE(name);
    try {
      VideoFileSource s(dir / name);
      // A backend that "opens" garbage must at least deliver nothing.
      EXPECT_FALSE(s.next());
    } catch (const FrameSourceError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fc
