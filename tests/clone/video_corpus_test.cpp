// The video-file source on every file of the fuzz_video_* corpora (synthetic MJPG seeds and
// the inputs the fuzzers once broke it with): each opens and delivers frames, or is refused
// or ended with FrameSourceError, never another exception; the frame count is a count (or
// -1, unknown) — a damaged header claiming 4.2 billion frames was converted to int, which is
// undefined behaviour (UBSan in the sanitizer job catches it here; regression-* files).
#include "core/clone/video_frame_source.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace fc {
namespace {

namespace fs = std::filesystem;

TEST(VideoCorpus, EveryFileOpensOrIsRefusedWithAFrameSourceError) {
  int files = 0, regressions = 0;
  for (const char* container : {"avi", "mp4", "mkv"}) {
    for (const auto& e : fs::directory_iterator(fs::path(FC_VIDEO_CORPUS_DIR) / (std::string("fuzz_video_") + container))) {
      ++files;
      const std::string name = e.path().filename().string();
      const bool regression = name.rfind("regression-", 0) == 0;
      regressions += regression;
      try {
        VideoFileSource source(e.path());
        EXPECT_TRUE(source.frameCount() == -1 || source.frameCount() > 0) << name << ": " << source.frameCount();
        int n = 0;
        while (n < 8 && source.next()) ++n;
        if (!regression) EXPECT_GT(n, 0) << name << ": a seed delivers frames";
      } catch (const FrameSourceError&) {
        EXPECT_TRUE(regression) << name << ": a seed must open";
      }
    }
  }
  EXPECT_GE(files, 3);
  EXPECT_GE(regressions, 2);
}

// Finding #26: damaged containers whose frame decodes to another size than the stream declares
// (an MJPEG AVI, named .mkv/.mp4 by the fuzzers, declaring 160x120 / 32x48 whose first JPEG is
// 2080x24 / 35x24). OpenCV 4.6's FFmpeg backend read past its frame buffer on them (ASan); #24's
// inputs (the declared width the larger one) made it assert. Each is now refused with a
// FrameSourceError naming the frame and both sizes, before any pixel is converted.
TEST(VideoCorpus, FrameOfAnotherSizeThanTheStreamDeclaresIsRefused) {
  const fs::path corpus(FC_VIDEO_CORPUS_DIR);
  for (const char* name : {"fuzz_video_mkv/regression-frame-shorter-than-declared.mkv",
                           "fuzz_video_mp4/regression-frame-shorter-than-declared.mp4",
                           "fuzz_video_mkv/regression-frame-size-assert.mkv",
                           "fuzz_video_mp4/regression-frame-size-assert.mp4"}) {
    SCOPED_TRACE(name);
    std::string error;
    int frames = 0;
    try {
      VideoFileSource source(corpus / name);
      while (frames < 8 && source.next()) ++frames;
    } catch (const FrameSourceError& e) {
      error = e.what();
    }
    EXPECT_EQ(frames, 0);
    EXPECT_NE(error.find("frame 0 decodes to"), std::string::npos) << error;
    EXPECT_NE(error.find("but its stream declares"), std::string::npos) << error;
  }
  // The exact sizes of the first one (FFmpeg's probe and decoder on this input).
  try {
    VideoFileSource source(corpus / "fuzz_video_mkv/regression-frame-shorter-than-declared.mkv");
    source.next();
    ADD_FAILURE() << "delivered a frame";
  } catch (const FrameSourceError& e) {
    EXPECT_NE(std::string(e.what()).find("decodes to 2080x24 but its stream declares 160x120"), std::string::npos)
        << e.what();
  }
}

// Finding #30: 3–5 KB damaged MP4s on which FFmpeg's mov demuxer asked for 1–2 GB in one block
// inside avformat_open_input (libFuzzer's out-of-memory). FFmpeg's single allocations are
// capped (av_max_alloc, 256 MiB): the demuxer's request fails and the file is refused.
TEST(VideoCorpus, MovHeaderAskingForGigabytesIsRefused) {
  for (int i = 1; i <= 3; ++i) {
    const std::string name = "fuzz_video_mp4/regression-mov-gigabyte-allocation-" + std::to_string(i) + ".mp4";
    SCOPED_TRACE(name);
    std::string error;
    try {
      VideoFileSource source(fs::path(FC_VIDEO_CORPUS_DIR) / name);
      for (int n = 0; n < 8 && source.next(); ++n) {
      }
    } catch (const FrameSourceError& e) {
      error = e.what();
    }
    EXPECT_NE(error.find("cannot decode video file"), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace fc
