// Writes the synthetic video seeds of fuzz_video_avi|mp4|mkv into corpus/:
// `fuzz_make_video_seeds <tests/fuzz/corpus>`. Tiny (32×24, 6 frames of a moving gradient,
// MJPG through OpenCV's FFmpeg writer, the codec `facecloner synth` writes) so that each
// fuzz input decodes in well under a millisecond; the real webcam clip is added by
// scripts/fuzz-campaign.sh from tests/data/external when it is there.
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_video_seeds <tests/fuzz/corpus>\n";
    return 2;
  }
  const fs::path dir = argv[1];
  const cv::Size size(32, 24);
  int failed = 0;
  for (const char* ext : {"avi", "mp4", "mkv"}) {
    const fs::path p = dir / (std::string("fuzz_video_") + ext) / (std::string("gradient_mjpg.") + ext);
    fs::create_directories(p.parent_path());
    cv::VideoWriter w(p.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, size);
    if (!w.isOpened()) {
      std::cerr << "cannot write " << p << "\n";
      ++failed;
      continue;
    }
    for (int i = 0; i < 6; ++i) {
      cv::Mat f(size, CV_8UC3);
      for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) f.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar(8 * x + 20 * i), uchar(10 * y), uchar(40 * i));
      w.write(f);
    }
  }
  return failed ? 1 : 0;
}
