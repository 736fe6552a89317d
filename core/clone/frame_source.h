#pragma once
// Where the cloning pipeline's frames come from: one interface for a camera, a video file, an
// image sequence, frames held in memory and the synthetic renderer, so the pipeline, the CLI
// and the studio never care which one runs.

#include "core/pose/head_pose.h"

#include <opencv2/core.hpp>

#include <optional>
#include <stdexcept>
#include <string>

namespace fc {

struct SourceFrame {
  int index = 0;               // 0, 1, 2, ... in the order delivered (a dropped frame keeps its number)
  cv::Mat image;               // BGR CV_8UC3
  double timeSec = 0;          // media time: index / fps for files, time since start for a camera
  std::optional<HeadPose> truePose;  // ground truth, when the source knows it (synthetic)
};

// A source that cannot be opened (no camera, unreadable file, empty folder). The message says
// what was tried and what to do instead.
class FrameSourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The next frame, or nothing at the end. Called from one thread (the capture stage).
  // A source that fails part-way (a camera unplugged, a truncated file) throws
  // FrameSourceError saying so instead of ending quietly, so the run is not mistaken for
  // a complete one. An empty image is allowed (the pipeline skips and counts it).
  virtual std::optional<SourceFrame> next() = 0;
  // True for a camera: frames keep coming whether or not they are consumed, so the pipeline
  // drops stale frames instead of queueing them.
  virtual bool live() const = 0;
  virtual double fps() const = 0;
  // Frames in the source, or -1 if unknown (camera).
  virtual int frameCount() const = 0;
  virtual std::string describe() const = 0;  // for logs and the CLI ("video movie.avi, 160x120, 68 frames")
  // Called by ClonePipeline::stop() from another thread while next() may be running. A source
  // whose next() can block for long (a camera that stopped sending, a network stream) makes
  // it return nothing soon after this, so stop() never hangs on a dead device.
  virtual void interrupt() {}
};

}  // namespace fc
