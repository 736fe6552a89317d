#include "core/clone/image_sequence_source.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <set>

namespace fc {

ImageSequenceSource::ImageSequenceSource(const std::filesystem::path& folder, double fps)
    : folder_(folder), fps_(fps > 0 ? fps : 25) {
  if (!std::filesystem::is_directory(folder)) throw FrameSourceError("image folder not found: " + folder.string());
  static const std::set<std::string> kExt{".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff"};
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (e.is_regular_file() && kExt.count(ext)) files_.push_back(e.path());
  }
  if (files_.empty()) throw FrameSourceError("no images (.png, .jpg, .bmp, .tif) in " + folder.string());
  std::sort(files_.begin(), files_.end());
}

std::optional<SourceFrame> ImageSequenceSource::next() {
  if (next_ >= files_.size()) return std::nullopt;
  SourceFrame f;
  f.index = int(next_);
  f.image = cv::imread(files_[next_].string(), cv::IMREAD_COLOR);
  if (f.image.empty()) throw FrameSourceError("cannot read image " + files_[next_].string());
  f.timeSec = f.index / fps_;
  ++next_;
  return f;
}

std::string ImageSequenceSource::describe() const {
  return "images " + folder_.string() + ", " + std::to_string(files_.size()) + " frames";
}

MemoryFrameSource::MemoryFrameSource(std::vector<cv::Mat> frames, double fps, int loops,
                                     std::vector<HeadPose> truePoses, bool live)
    : frames_(std::move(frames)), poses_(std::move(truePoses)), fps_(fps > 0 ? fps : 30),
      loops_(std::max(1, loops)), live_(live) {
  if (frames_.empty()) throw FrameSourceError("no frames in memory");
  if (!poses_.empty() && poses_.size() != frames_.size())
    throw std::invalid_argument("MemoryFrameSource: one true pose per frame");
}

std::optional<SourceFrame> MemoryFrameSource::next() {
  if (next_ >= frameCount()) return std::nullopt;
  const size_t i = size_t(next_) % frames_.size();
  SourceFrame f;
  f.index = next_++;
  f.image = frames_[i];
  f.timeSec = f.index / fps_;
  if (!poses_.empty()) f.truePose = poses_[i];
  return f;
}

std::string MemoryFrameSource::describe() const {
  return "memory, " + std::to_string(frames_.size()) + " frames x " + std::to_string(loops_);
}

}  // namespace fc
