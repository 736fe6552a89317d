#include "core/clone/video_frame_source.h"

#include "core/clone/ffmpeg_video_reader.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <string>
#include <limits>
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

// Whether FFmpeg (OpenCV's file backend) reads the frame count from the container or makes it
// up from duration × frame rate, which for Matroska/WebM, streams and variable-rate video is
// an estimate, so ending "early" proves nothing. Exact: AVI (its header and index count the
// frames) and MP4/QuickTime (the sample table does, variable rate or not; a file cut before
// its sample table does not open at all). Decided from the file's first bytes, not its name.
bool containerCountsFrames(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char head[12] = {};
  if (!in.read(head, sizeof head)) return false;
  const std::string h(head, sizeof head);
  const bool avi = h.compare(0, 4, "RIFF") == 0 && h.compare(8, 4, "AVI ") == 0;
  const std::string box = h.substr(4, 4);
  const bool isoMedia = box == "ftyp" || box == "moov" || box == "mdat" || box == "wide" || box == "free";
  return avi || isoMedia;
}

}  // namespace

VideoFileSource::VideoFileSource(const std::filesystem::path& path) : path_(path) {
  if (!std::filesystem::is_regular_file(path)) throw FrameSourceError("video file not found: " + path.string());
  // FFmpeg directly, not cv::VideoCapture: OpenCV 4.6's FFmpeg backend reads past its frame
  // buffer on a file whose frames decode to another size than the container declares
  // (finding #26; ffmpeg_video_reader.h says why it cannot be guarded from outside OpenCV).
  reader_ = std::make_unique<detail::FfmpegVideoReader>(path);
  const double f = reader_->fps();
  if (f > 0 && f < 1000) fps_ = f;
  const double n = double(reader_->frameCount());
  // A damaged header can claim billions of frames (4.2e9 converted to int was undefined
  // behaviour, found by fuzz_video_avi/mp4): beyond int's range the count is unknown.
  if (n > 0 && n < double(std::numeric_limits<int>::max())) count_ = int(n);
  countIsExact_ = containerCountsFrames(path);
}

VideoFileSource::~VideoFileSource() = default;

std::optional<SourceFrame> VideoFileSource::next() {
  cv::Mat m;
  bool read = false;
  try {
    read = reader_->read(m, next_);
  } catch (const cv::Exception& e) {
    // (cv::rotate / conversion of a damaged frame: the file's problem, so the source's error.)
    throw FrameSourceError("video " + path_.string() + ": frame " + std::to_string(next_) +
                           " cannot be decoded, the file is damaged (" + e.err + ")");
  }
  // A frame whose decoded size is not the stream's is refused inside read() (FrameSourceError
  // naming the frame): OpenCV's backend turned it into an assert (#24) or an over-read (#26).
  if (!read || m.empty()) {
    // The container says how many frames there are. Ending well short of that is a cut or
    // damaged file, and a run on it must not look complete. Only where the count is the
    // container's own (containerCountsFrames); one frame of slack for writers that round.
    if (countIsExact_ && count_ > 0 && next_ < count_ - 1) {
      std::ostringstream s;
      s << "video " << path_.string() << " ended after " << next_ << " of the " << count_
        << " frames its header announces: the file is truncated or damaged";
      throw FrameSourceError(s.str());
    }
    return std::nullopt;
  }
  SourceFrame f;
  f.index = next_++;
  f.image = m;
  f.timeSec = f.index / fps_;
  return f;
}

std::string VideoFileSource::describe() const {
  std::ostringstream s;
  s << "video " << path_.string() << ", " << reader_->width() << "x" << reader_->height() << ", " << fps_
    << " fps, " << count_ << " frames";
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

void boundCameraReads() {
  // OpenCV 4.6's V4L2 backend waits in select() for up to OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT
  // seconds (default 10) per read, read once, at its first read in the process: a hung camera
  // would hold next() — and interrupt(), which is only looked at between reads — that long.
  // A user's own setting wins.
  ::setenv("OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT", std::to_string(kCameraReadTimeoutMs / 1000).c_str(), 0);
}

CameraSource::CameraSource(int device, int width, int height) : device_(device) {
  boundCameraReads();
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
  // Later OpenCV releases take the bound as a property of the V4L2 capture too; 4.6 ignores
  // it there (false), the environment above covers it.
  cap_.set(cv::CAP_PROP_READ_TIMEOUT_MSEC, kCameraReadTimeoutMs);
  cap_.set(cv::CAP_PROP_FRAME_WIDTH, width);
  cap_.set(cv::CAP_PROP_FRAME_HEIGHT, height);
  const double f = cap_.get(cv::CAP_PROP_FPS);
  if (f > 0 && f < 1000) fps_ = f;
  start_ = std::chrono::steady_clock::now();
}

std::optional<SourceFrame> CameraSource::next() {
  cv::Mat m;
  // A USB camera may miss a frame or two; one that delivers nothing for kRetries reads in a
  // row (about a second at 30 fps) or for kGoneAfter (a read that hangs returns after
  // kCameraReadTimeoutMs) is gone.
  constexpr int kRetries = 30;
  constexpr auto kGoneAfter = std::chrono::milliseconds(3 * kCameraReadTimeoutMs);
  int failures = 0;
  const auto firstTry = std::chrono::steady_clock::now();
  while (!cap_.read(m) || m.empty()) {
    if (interrupted_) return std::nullopt;
    if (++failures >= kRetries || std::chrono::steady_clock::now() - firstTry > kGoneAfter) {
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
