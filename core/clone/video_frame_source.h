#pragma once
// Camera and video-file frame sources: cameras over OpenCV videoio (V4L2), files decoded by
// FFmpeg's libraries directly (ffmpeg_video_reader.h: OpenCV 4.6's FFmpeg backend over-reads
// on damaged files, finding #26). Never highgui (it links Qt5, see the stack notes).

#include "core/clone/frame_source.h"

#include <opencv2/videoio.hpp>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <vector>

namespace fc {
namespace detail {
class FfmpegVideoReader;
}

class VideoFileSource final : public FrameSource {
 public:
  // Throws FrameSourceError if the file is missing or FFmpeg cannot decode it. next() throws
  // FrameSourceError ("truncated") when an AVI or MP4 ends before the frames it counts; other
  // containers (Matroska, WebM, streams) only estimate their count, and end quietly. A frame
  // that decodes to another size than the stream declares is a FrameSourceError naming it.
  explicit VideoFileSource(const std::filesystem::path& path);
  ~VideoFileSource() override;
  std::optional<SourceFrame> next() override;
  bool live() const override { return false; }
  double fps() const override { return fps_; }
  int frameCount() const override { return count_; }
  std::string describe() const override;

 private:
  std::filesystem::path path_;
  std::unique_ptr<detail::FfmpegVideoReader> reader_;
  double fps_ = 25;
  int count_ = -1, next_ = 0;
  bool countIsExact_ = false;  // the container counts its frames (AVI, MP4): an early end is a cut
};

// How long one camera read may block before it returns empty (a hung or unplugged camera),
// so interrupt() and the "camera stopped" error come within a few seconds. Whole seconds:
// OpenCV 4.6's V4L2 backend takes its bound in seconds.
constexpr int kCameraReadTimeoutMs = 1000;
// Sets that bound for OpenCV's V4L2 backend (before its first read in the process; a value
// the user put in the environment is kept). CameraSource calls it.
void boundCameraReads();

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
