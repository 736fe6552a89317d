#pragma once
// Video files decoded with FFmpeg's own libraries (libavformat, libavcodec, libswscale), for
// VideoFileSource. Private to fc_clone: no FFmpeg header leaks out of this module.
//
// Why not cv::VideoCapture for files (it was, until finding #26 of docs/reliability.md):
// OpenCV 4.6's FFmpeg backend converts every decoded frame into a buffer sized by the
// decoder's coded width × height at the first frame, and hands it out as a cv::Mat sized by
// the width × height the *container* declares (its AVCodecParameters). A damaged file whose
// frames decode to another size than the header says (an MJPEG AVI declaring 160×120 whose
// frame is a 2080×24 JPEG) makes VideoCapture::read copy rows past the end of that buffer
// (ASan: heap-buffer-overflow in cv::Mat::copyTo), or assert (_step >= minstep, #24) when the
// declared width is the larger one. None of the sizes involved is visible through
// VideoCapture's properties (CAP_PROP_FRAME_WIDTH/HEIGHT are the container's), so the check
// cannot be made from outside OpenCV. This reader decodes with the same FFmpeg (OpenCV's
// backend links it anyway, Debian 12: 5.1), converts each frame into a cv::Mat of that
// frame's own size, and refuses a frame whose size is not the one the stream declares.
#include "core/clone/frame_source.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace fc::detail {

class FfmpegVideoReader {
 public:
  // Opens the file's best video stream and its decoder. Throws FrameSourceError (naming the
  // file) if FFmpeg cannot read the container, it has no video stream, no decoder exists for
  // its codec, or the stream declares no usable frame size.
  explicit FfmpegVideoReader(const std::filesystem::path& path);
  ~FfmpegVideoReader();
  FfmpegVideoReader(const FfmpegVideoReader&) = delete;
  FfmpegVideoReader& operator=(const FfmpegVideoReader&) = delete;

  // The next frame, BGR, turned upright by the stream's display matrix (as OpenCV's backend
  // does by default); false at the end of the stream (or after too many undecodable packets
  // in a row). Throws FrameSourceError naming `index` if the frame decodes to another size
  // than the stream declares.
  bool read(cv::Mat& bgr, int index);

  int width() const;   // as delivered (after rotation)
  int height() const;
  // Average frame rate; 0 if the stream gives none.
  double fps() const;
  // The container's frame count; where it keeps none, duration × rate (an estimate), as
  // OpenCV's CAP_PROP_FRAME_COUNT; ≤ 0 if neither is known.
  std::int64_t frameCount() const;
  // "avi", "mov,mp4,m4a,3gp,3g2,mj2", "matroska,webm", … and the codec's name.
  std::string container() const;
  std::string codec() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fc::detail
