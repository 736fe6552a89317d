// The short soak (issue 9; `facecloner soak` is the 100k-frame one): a few thousand frames of
// the whole pipeline with the real head tracker, the face blacked out for a second several
// times. Every loss must be seen as a loss and followed by tracking again, and resident
// memory must not grow with the frames processed.
#include "core/clone/population_soak.h"
#include "core/clone/soak.h"

#include <gtest/gtest.h>

namespace fc {
namespace {

TEST(Soak, EveryInducedLossIsRecoveredAndMemoryStaysFlat) {
  SoakOptions o;
  o.frames = 2000;
  o.lossEvery = 400;  // losses at 400, 800, 1200, 1600
  o.lossFrames = 30;
  o.warmupFrames = 300;
  const SoakReport r = runSoak(o);
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.frames, o.frames);
  ASSERT_EQ(r.losses.size(), 4u);
  for (const auto& l : r.losses) {
    EXPECT_TRUE(l.detected) << "loss at " << l.start << " was not reported as lost";
    EXPECT_GE(l.recoveredAfter, 0) << "no tracking within " << o.recoverWithin << " frames after the loss at " << l.start;
  }
  // Frames outside the losses are tracked: the run is not just "lost" throughout.
  EXPECT_GT(r.tracking, o.frames - long(r.losses.size()) * (o.lossFrames + o.recoverWithin) - 20);
  // Memory: after warm-up, 1700 frames may not add more than 16 MB (≈ 10 kB a frame would
  // already pass that: a per-frame leak of one image or one mesh copy is far above it).
  EXPECT_GT(r.rssAfterWarmup, 0);
  EXPECT_LT(r.rssEnd - r.rssAfterWarmup, 16l << 20) << "RSS grew from " << r.rssAfterWarmup << " to " << r.rssEnd;
  RecordProperty("rss_start", r.rssStart);
  RecordProperty("rss_after_warmup", r.rssAfterWarmup);
  RecordProperty("rss_end", r.rssEnd);
  RecordProperty("seconds", int(r.seconds));
}

// Issue 21's soak, short: one test face of the population under the occluder and a fast
// turn, with black frames and lighting jumps. Every black frame must be reported lost (a
// frame with no face is the plainest loss), and the silent failures are counted per frame.
TEST(Soak, PopulationSoakReportsBlackFramesLostAndCountsSilentFailures) {
  const auto dir = defaultPopulationDir();
  if (dir.empty()) GTEST_SKIP() << "no face population (tests/data/population)";
  std::vector<PopulationFace> faces;
  for (const auto& f : populationSplit(readPopulation(dir), "test"))
    if (f.id == "voc001322_man_left") faces.push_back(f);
  ASSERT_EQ(faces.size(), 1u);
  PopulationSoakOptions o;
  o.frames = 240;
  o.caseFrames = 120;
  o.motions = {"occluder70", "yaw60"};
  o.width = 320;
  o.height = 240;
  o.lossEvery = 50;  // black frames 50–54 and 100–104 of each case
  o.lossFrames = 5;
  o.lightJumpEvery = 30;
  o.lightJumpFrames = 8;
  o.warmupCases = 1;
  const PopulationSoakReport r = runPopulationSoak(faces, o);
  EXPECT_EQ(r.frames, 240);
  ASSERT_EQ(r.cases.size(), 2u);
  EXPECT_EQ(r.blackFrames, 20);
  EXPECT_EQ(r.blackFramesLost, r.blackFrames) << "a black frame was reported tracked";
  long silent = 0;
  for (const auto& c : r.cases) {
    EXPECT_EQ(c.frames, 120) << c.motion;
    EXPECT_LT(c.lost, c.frames / 2) << c.motion << ": the run is not just lost throughout";
    silent += c.silentFailures;
  }
  EXPECT_EQ(silent, r.silentFailures);
  // The goal is 0 (issue 21). Measured: 11 of these 240 frames in session 8 (occluder70, around
  // the hand and the lighting jumps), 0 since session 10 (recoveries need a match of at least
  // ChmOptions::occludedBelow; docs/reliability.md has the long soaks). Two frames of slack for
  // another compiler's rounding (the sanitizer job builds with clang).
  EXPECT_LE(r.silentFailures, 2) << "frames reported tracked while more than 10 degrees wrong";
  RecordProperty("silent_failures", int(r.silentFailures));
  RecordProperty("lost", int(r.lost));
}

TEST(Soak, LossInjectingSourceBlacksOutExactlyTheScheduledFrames) {
  std::vector<cv::Mat> frames{cv::Mat(8, 8, CV_8UC3, cv::Scalar(50, 60, 70)), cv::Mat(8, 8, CV_8UC3, cv::Scalar(1, 2, 3))};
  LossInjectingSource s(frames, 20, [](long i) { return i >= 5 && i < 9; });
  EXPECT_EQ(s.frameCount(), 20);
  int n = 0;
  while (auto f = s.next()) {
    EXPECT_EQ(f->index, n);
    const bool black = cv::countNonZero(f->image.reshape(1)) == 0;
    EXPECT_EQ(black, n >= 5 && n < 9) << n;
    ++n;
  }
  EXPECT_EQ(n, 20);
}

}  // namespace
}  // namespace fc
