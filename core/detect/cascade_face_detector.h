#pragma once
// The robust second detector: OpenCV's trained frontal-face cascade (opencv-data). Used as
// is — OpenCV's CascadeClassifier is the well-kept implementation; nothing here re-trains it.

#include <filesystem>

#include <opencv2/objdetect.hpp>

#include "core/detect/face_detector.h"

namespace fc {

class CascadeFaceDetector : public FaceDetector {
 public:
  // `cascadeFile` defaults to the Haar frontal-face "alt2" cascade in opencvDataDir().
  explicit CascadeFaceDetector(const std::filesystem::path& cascadeFile = {});
  std::vector<FaceCandidate> detect(const cv::Mat& bgr) override;
  DetectorKind kind() const override { return DetectorKind::Cascade; }

  // Smallest face searched for, as a fraction of the image's shorter side. The search runs
  // on a copy reduced so that this size is 1.2 cascade windows (24 px): the cost then
  // depends on this fraction, not on the camera's resolution.
  double minFaceFraction = 0.1;
  // Ratio between the pyramid's scales. 1.2 rather than OpenCV's usual 1.1: on the dlib test
  // faces it found the same 24/25 with 1 false positive instead of 4, in 60% of the time
  // (docs/detection.md).
  double scaleStep = 1.2;

 private:
  cv::CascadeClassifier cascade_;
};

// The cascade file OpenCV ships under opencvDataDir(), e.g. "haarcascades/haarcascade_eye.xml".
// Throws DetectError if it does not exist or does not load.
cv::CascadeClassifier loadOpenCvCascade(const std::filesystem::path& relativeOrAbsolute);

}  // namespace fc
