#pragma once
// Camera and video-file frame sources over OpenCV videoio (the well-kept library: V4L2 for
// cameras, FFmpeg for files). Never highgui (it links Qt5, see the stack notes).

#include "core/clone/frame_source.h"

#include <opencv2/videoio.hpp>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <vector>

namespace fc {

class VideoFileSource final : public FrameSource {
 public:
  // Throws FrameSourceError if the file is missing or no backend can decode it.
  explicit VideoFileSource(const std::filesystem::path& path);
  std::optional<SourceFrame> next() override;
  bool live() const override { return false; }
  double fps() const override { return fps_; }
  int frameCount() const override { return count_; }
  std::string describe() const override;

 private:
  std::filesystem::path path_;
  cv::VideoCapture cap_;
  double fps_ = 25;
  int count_ = -1, next_ = 0;
};

// /dev/video* device numbers present on this machine (the V4L2 devices OpenCV can open).
std::vector<int> listV4l2Devices();

class CameraSource final : public FrameSource {
 public:
  // Opens /dev/video<device> through V4L2. Throws FrameSourceError saying "no camera" (with
  // the devices that do exist, if any, and the hint to pass a video file instead).
  explicit CameraSource(int device = 0, int width = 640, int height = 480);
  std::optional<SourceFrame> next() override;
  bool live() const override { return true; }
  double fps() const override { return fps_; }
  int frameCount() const override { return -1; }
  std::string describe() const override;
  void interrupt() override { interrupted_ = true; }

 private:
  int device_;
  std::atomic<bool> interrupted_{false};
  cv::VideoCapture cap_;
  double fps_ = 30;
  int next_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace fc
