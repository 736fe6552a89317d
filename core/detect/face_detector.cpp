#include "core/detect/face_detector.h"

#include <cstdlib>

#include "core/detect/cascade_face_detector.h"
#include "core/detect/skin_pca_face_detector.h"
#include "core/mesh/builtin_avatars.h"

namespace fc {

// The cascade measured better on the dlib faces and the webcam video (docs/detection.md).
DetectorKind defaultDetectorKind() { return DetectorKind::Cascade; }

const char* toString(DetectorKind kind) {
  switch (kind) {
    case DetectorKind::Cascade: return "cascade";
    case DetectorKind::SkinPca: return "skin-pca";
  }
  return "?";
}

std::unique_ptr<FaceDetector> makeFaceDetector(DetectorKind kind) {
  switch (kind) {
    case DetectorKind::Cascade: return std::make_unique<CascadeFaceDetector>();
    case DetectorKind::SkinPca: return std::make_unique<SkinPcaFaceDetector>(SkinPcaFaceDetector::fromResources());
  }
  throw DetectError("unknown detector kind");
}

std::filesystem::path detectResourceDir() { return resourceDir() / "detect"; }

std::filesystem::path opencvDataDir() {
  if (const char* env = std::getenv("FC_OPENCV_DATA_DIR"); env && *env) return env;
  return "/usr/share/opencv4";
}

}  // namespace fc
