// libFuzzer target: arbitrary bytes as a video file (one binary per container, chosen by
// FC_FUZZ_VIDEO_EXT: .avi, .mp4, .mkv), through fc::VideoFileSource — OpenCV's FFmpeg
// backend underneath, so the damaged-container paths of `facecloner clone movie.avi` and the
// studio's video source. Seeds: small synthetic MJPG containers (make_video_seeds.cpp) and,
// in scripts/fuzz-campaign.sh, the real kphotoalbum webcam clip. Contract: opening either
// throws FrameSourceError or gives a source whose frames are non-empty BGR images of one
// size, delivered in order; a read may end with FrameSourceError (truncation). Any other
// exception escapes and is a finding. Only the first frames are read: each input must stay
// cheap, and the container parsing happens at open and on the first reads.
#include "core/clone/video_frame_source.h"
#include "tests/fuzz/fuzz_input_file.h"

#include <opencv2/core/utils/logger.hpp>

#ifndef FC_FUZZ_VIDEO_EXT
#error "define FC_FUZZ_VIDEO_EXT (\".avi\", \".mp4\", \".mkv\")"
#endif

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  ::setenv("OPENCV_VIDEOIO_PRIORITY_GPHOTO2", "0", 0);  // its USB autodetect leaks (ci-sanitizers.sh)
  ::setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0);            // AV_LOG_QUIET: FFmpeg's complaints flood the log
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr int kFramesRead = 8;
  const auto path = fc::fuzz::writeInput(data, size, FC_FUZZ_VIDEO_EXT);
  try {
    fc::VideoFileSource source(path);
    cv::Size first;
    int last = -1;
    for (int i = 0; i < kFramesRead; ++i) {
      const auto f = source.next();
      if (!f) break;
      if (f->image.empty() || f->image.type() != CV_8UC3) fc::fuzz::violated("VideoFileSource", "an empty or non-BGR frame");
      if (i == 0) first = f->image.size();
      else if (f->image.size() != first) fc::fuzz::violated("VideoFileSource", "frame size changed without an error");
      if (f->index <= last) fc::fuzz::violated("VideoFileSource", "frame indices out of order");
      last = f->index;
    }
  } catch (const fc::FrameSourceError&) {
    // Refused at open, or ended with a reason.
  }
  return 0;
}
