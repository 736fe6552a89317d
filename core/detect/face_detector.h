#pragma once
// Face detection (paper §2, first step): where are the faces in a frame?
//
// Two detectors behind one interface, so the tracker (core/track) can initialise and
// re-detect without caring which one runs:
//   - DetectorKind::Cascade  OpenCV's LBP/Haar frontal-face cascades (package opencv-data).
//   - DetectorKind::BlazeFace MediaPipe's BlazeFace network through OpenCV DNN; also gives
//                            eye, nose and mouth keypoints (blazeface_detector.h).
//   - DetectorKind::SkinPca  the paper's own: skin-colour histogram back-projection gives
//                            candidate regions, a PCA "average face" verifies them and
//                            rejects non-faces by reconstruction error.
// The default is whichever measured better on real faces (docs/detection.md).
//
// Usage:
//   auto det = fc::makeFaceDetector();            // default kind, default resources
//   for (const auto& c : det->detect(bgrFrame))   // best first
//     auto fp = fc::initFeaturePoints(bgrFrame, c.box);   // core/detect/feature_point_init.h

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace fc {

struct FaceCandidate {
  // Face box in image pixels, square, roughly brows to chin and cheek to cheek: the Haar
  // cascade's convention, which the feature-point mean shape was calibrated on. The skin +
  // PCA detector's average face was cut with the cascade's box, so it aims at the same
  // framing, less precisely; BlazeFace's tighter box is mapped onto it
  // (blazeBoxToCascadeBox) (docs/detection.md).
  cv::Rect2f box;
  // Higher is more face-like, in [0, 1]; comparable within one detector only.
  float score = 0;
  // Face keypoints the detector itself regressed, image pixels; BlazeFace gives 6 in
  // fc::BlazeFaceKeypoint order (eyes, nose tip, mouth centre, ears), the others none.
  std::vector<cv::Point2f> keypoints;
};

enum class DetectorKind { Cascade, SkinPca, BlazeFace };
DetectorKind defaultDetectorKind();
const char* toString(DetectorKind kind);  // "cascade", "skin-pca", "blazeface"
// The inverse of toString; throws std::invalid_argument for an unknown name.
DetectorKind detectorKindFromString(const std::string& name);

// Missing or unreadable model files (cascade XML, skin histogram, PCA face).
class DetectError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FaceDetector {
 public:
  virtual ~FaceDetector() = default;
  // All faces found in an 8-bit BGR (or grey) image, best score first; empty if none.
  // Thread-compatible: one detector per thread.
  virtual std::vector<FaceCandidate> detect(const cv::Mat& bgr) = 0;
  virtual DetectorKind kind() const = 0;
};

// Throws DetectError if a model file is missing. Models are read from detectResourceDir()
// (skin histogram, PCA face) and opencvDataDir() (cascades).
std::unique_ptr<FaceDetector> makeFaceDetector(DetectorKind kind = defaultDetectorKind());

// resources/detect (under fc::resourceDir()).
std::filesystem::path detectResourceDir();
// OpenCV's data folder with haarcascades/ and lbpcascades/: $FC_OPENCV_DATA_DIR if set,
// else /usr/share/opencv4 (Debian's opencv-data).
std::filesystem::path opencvDataDir();

}  // namespace fc
