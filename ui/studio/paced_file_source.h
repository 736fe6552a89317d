#pragma once
// PacedFileSource: a video file (or image folder) played as a user watches it — at the
// file's own frame rate on a steady clock, looping without a restart when asked. The
// cloning pipeline reads a file as fast as it can (right for `facecloner clone`, wrong in
// the studio: a 4.5 s clip raced by in 0.5 s and every restart re-calibrated the neutral
// face). Here a loop re-opens the file inside the same source, so the pipeline — and its
// calibration — keep running, and times and frame numbers keep increasing across loops.
// It reports itself live(): when analysis is slower than the file, stale frames are
// dropped and the clock is kept, as with a camera.
#include "core/clone/frame_source.h"

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>

namespace fc::ui {

class PacedFileSource final : public FrameSource {
 public:
  using Opener = std::function<std::unique_ptr<FrameSource>()>;
  // `open` makes the inner source (called now and at each loop); it throws
  // FrameSourceError as the inner source does. `name` is what describe() shows.
  PacedFileSource(Opener open, bool loop, std::string name);
  std::optional<SourceFrame> next() override;
  bool live() const override { return true; }
  double fps() const override { return fps_; }
  int frameCount() const override { return loop_ ? -1 : count_; }
  std::string describe() const override;
  void interrupt() override { interrupted_ = true; }
  // Frames in one pass of the file (-1 when the container does not say).
  int framesPerPass() const { return count_; }
  // Completed passes (loops) so far; read from any thread.
  int loops() const { return loops_; }

 private:
  Opener open_;
  std::unique_ptr<FrameSource> inner_;
  bool loop_;
  std::string name_;
  double fps_ = 25;
  int count_ = -1;
  std::atomic<int> loops_{0};
  std::atomic<bool> interrupted_{false};
  int delivered_ = 0;
  double passStart_ = 0;   // media time at which the current pass began
  double lastInner_ = 0;   // the inner source's time of the last frame of this pass
  std::chrono::steady_clock::time_point clockStart_;
  bool started_ = false;
};

}  // namespace fc::ui
