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

}  // namespace
}  // namespace fc
