#pragma once
// The soak run of issue 9: many frames through the whole ClonePipeline (real head tracker,
// feature tracking, deformation) with the face taken away for a while every few thousand
// frames, measuring resident memory and whether the tracker finds the face again after every
// loss. Frames are the default avatar drawn by core/track's OpenCV-only renderer, rendered
// once and cycled, so the run needs no display and costs only the pipeline's own time.
// Used by `facecloner soak` (long runs) and tests/clone/soak_test.cpp (a short one).

#include "core/clone/frame_source.h"

#include <functional>
#include <string>
#include <vector>

namespace fc {

// Resident set size of this process in bytes (/proc/self/statm), 0 where unavailable.
long residentBytes();

struct SoakOptions {
  long frames = 100000;
  int cycleFrames = 150;      // pre-rendered frames of a seamless head motion, replayed
  int lossEvery = 3000;       // a loss starts every lossEvery frames (none in the first cycle)...
  int lossFrames = 30;        // ...and lasts this long (black frames: 1 s at 30 fps)
  int recoverWithin = 60;     // a loss counts as recovered if tracking resumes this soon after it
  int width = 320, height = 240;
  std::string tracker = "chm";
  long warmupFrames = 500;    // RSS is taken again after these: allocations of the first frames are not a leak
};

struct SoakLoss {
  long start = 0;             // first black frame
  bool detected = false;      // the pipeline said "lost" during the black frames
  long recoveredAfter = -1;   // frames from the end of the black frames to tracking again (-1: never)
};

struct SoakReport {
  long frames = 0, tracking = 0, lost = 0;
  double seconds = 0;
  long rssStart = 0, rssAfterWarmup = 0, rssEnd = 0, rssMax = 0;  // bytes
  std::vector<SoakLoss> losses;
  std::string error;          // the pipeline's, if it stopped on one
  int recoveries() const;
};

// Runs it; `progress` (optional) is called every 1000 frames from the pipeline's thread.
SoakReport runSoak(const SoakOptions& o, const std::function<void(const SoakReport&)>& progress = {});

// The frame source of the soak: `frames` cycled up to `total`, with frame i black whenever
// `isLoss(i)`. Frames keep their indices and times as if the camera kept running.
class LossInjectingSource final : public FrameSource {
 public:
  LossInjectingSource(std::vector<cv::Mat> frames, long total, std::function<bool(long)> isLoss, double fps = 30);
  std::optional<SourceFrame> next() override;
  bool live() const override { return false; }
  double fps() const override { return fps_; }
  int frameCount() const override { return int(total_); }
  std::string describe() const override;

 private:
  std::vector<cv::Mat> frames_;
  cv::Mat black_;
  long total_, next_ = 0;
  std::function<bool(long)> isLoss_;
  double fps_;
};

}  // namespace fc
