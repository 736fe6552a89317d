#include "core/clone/video_frame_source.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <sstream>
#include <thread>

namespace fc {
namespace {

// Cameras may deliver grey or BGRA; the pipeline's contract is BGR.
cv::Mat toBgr(const cv::Mat& m) {
  if (m.channels() == 3) return m;
  cv::Mat out;
  cv::cvtColor(m, out, m.channels() == 1 ? cv::COLOR_GRAY2BGR : cv::COLOR_BGRA2BGR);
  return out;
}

}  // namespace

VideoFileSource::VideoFileSource(const std::filesystem::path& path) : path_(path) {
  if (!std::filesystem::is_regular_file(path)) throw FrameSourceError("video file not found: " + path.string());
  if (!cap_.open(path.string(), cv::CAP_ANY) || !cap_.isOpened())
    throw FrameSourceError("cannot decode video file " + path.string() + " (no OpenCV videoio backend read it)");
  const double f = cap_.get(cv::CAP_PROP_FPS);
  if (f > 0 && f < 1000) fps_ = f;
  const double n = cap_.get(cv::CAP_PROP_FRAME_COUNT);
  if (n > 0) count_ = int(n);
}

std::optional<SourceFrame> VideoFileSource::next() {
  cv::Mat m;
  if (!cap_.read(m) || m.empty()) {
    // The container's header says how many frames there are. Ending well short of that is a
    // cut or damaged file, and a run on it must not look complete. One frame of slack: some
    // containers only estimate the count from duration × rate.
    if (count_ > 0 && next_ < count_ - 1) {
      std::ostringstream s;
      s << "video " << path_.string() << " ended after " << next_ << " of the " << count_
        << " frames its header announces: the file is truncated or damaged";
      throw FrameSourceError(s.str());
    }
    return std::nullopt;
  }
  SourceFrame f;
  f.index = next_++;
  f.image = toBgr(m);
  f.timeSec = f.index / fps_;
  return f;
}

std::string VideoFileSource::describe() const {
  std::ostringstream s;
  s << "video " << path_.string() << ", " << int(cap_.get(cv::CAP_PROP_FRAME_WIDTH)) << "x"
    << int(cap_.get(cv::CAP_PROP_FRAME_HEIGHT)) << ", " << fps_ << " fps, " << count_ << " frames";
  return s.str();
}

std::vector<int> listV4l2Devices() {
  std::vector<int> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/dev", ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("video", 0) != 0 || n.size() == 5) continue;
    const std::string digits = n.substr(5);
    if (std::all_of(digits.begin(), digits.end(), ::isdigit)) out.push_back(std::stoi(digits));
  }
  std::sort(out.begin(), out.end());
  return out;
}

CameraSource::CameraSource(int device, int width, int height) : device_(device) {
  const auto devices = listV4l2Devices();
  auto fail = [&](const std::string& why) {
    std::ostringstream s;
    s << "no camera: " << why << ". ";
    if (devices.empty()) {
      s << "No V4L2 device (/dev/video*) exists on this machine";
    } else {
      s << "V4L2 devices present:";
      for (int d : devices) s << " /dev/video" << d;
    }
    s << ". Pass a video file or an image folder instead.";
    throw FrameSourceError(s.str());
  };
  if (std::find(devices.begin(), devices.end(), device) == devices.end())
    fail("/dev/video" + std::to_string(device) + " does not exist");
  if (!cap_.open(device, cv::CAP_V4L2) || !cap_.isOpened())
    fail("/dev/video" + std::to_string(device) + " could not be opened through V4L2");
  cap_.set(cv::CAP_PROP_FRAME_WIDTH, width);
  cap_.set(cv::CAP_PROP_FRAME_HEIGHT, height);
  const double f = cap_.get(cv::CAP_PROP_FPS);
  if (f > 0 && f < 1000) fps_ = f;
  start_ = std::chrono::steady_clock::now();
}

std::optional<SourceFrame> CameraSource::next() {
  cv::Mat m;
  // A USB camera may miss a frame or two; one that delivers nothing for kRetries reads in a
  // row (about a second at 30 fps, V4L2 reads block for up to a frame time) is gone.
  constexpr int kRetries = 30;
  int failures = 0;
  while (!cap_.read(m) || m.empty()) {
    if (interrupted_) return std::nullopt;
    if (++failures >= kRetries) {
      std::ostringstream s;
      s << "camera /dev/video" << device_ << " stopped delivering frames after " << next_
        << " frames (unplugged, or taken by another program)";
      throw FrameSourceError(s.str());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  SourceFrame f;
  f.index = next_++;
  f.image = toBgr(m);
  f.timeSec = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return f;
}

std::string CameraSource::describe() const {
  std::ostringstream s;
  s << "camera /dev/video" << device_ << " (V4L2), " << int(cap_.get(cv::CAP_PROP_FRAME_WIDTH)) << "x"
    << int(cap_.get(cv::CAP_PROP_FRAME_HEIGHT)) << ", " << fps_ << " fps";
  return s.str();
}

}  // namespace fc
