#pragma once
// Frames from still images: every readable image of a folder in name order (frame_0001.png,
// ...), and frames already in memory (benchmarks, tests, pre-rendered ground truth).

#include "core/clone/frame_source.h"

#include <filesystem>
#include <vector>

namespace fc {

class ImageSequenceSource final : public FrameSource {
 public:
  // Throws FrameSourceError if the folder is missing or holds no .png/.jpg/.jpeg/.bmp/.tif(f).
  explicit ImageSequenceSource(const std::filesystem::path& folder, double fps = 25);
  std::optional<SourceFrame> next() override;  // throws FrameSourceError for an unreadable file
  bool live() const override { return false; }
  double fps() const override { return fps_; }
  int frameCount() const override { return int(files_.size()); }
  std::string describe() const override;

 private:
  std::filesystem::path folder_;
  std::vector<std::filesystem::path> files_;
  double fps_;
  size_t next_ = 0;
};

class MemoryFrameSource final : public FrameSource {
 public:
  // loops > 1 replays the frames (indices keep counting). truePoses: optional, one per frame.
  MemoryFrameSource(std::vector<cv::Mat> frames, double fps = 30, int loops = 1,
                    std::vector<HeadPose> truePoses = {}, bool live = false);
  std::optional<SourceFrame> next() override;
  bool live() const override { return live_; }
  double fps() const override { return fps_; }
  int frameCount() const override { return int(frames_.size()) * loops_; }
  std::string describe() const override;

 private:
  std::vector<cv::Mat> frames_;
  std::vector<HeadPose> poses_;
  double fps_;
  int loops_;
  bool live_;
  int next_ = 0;
};

}  // namespace fc
