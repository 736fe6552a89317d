#include "core/detect/face_detector.h"

#include <cstdlib>

#include "core/detect/blazeface_detector.h"
#include "core/detect/cascade_face_detector.h"
#include "core/detect/skin_pca_face_detector.h"
#include "core/mesh/builtin_avatars.h"

namespace fc {

// BlazeFace measured better than the cascade on the dlib faces (25/25 against 24/25) in
// half the time per 640×480 frame, and its keypoints align the feature points without the
// eye cascade (docs/detection.md).
DetectorKind defaultDetectorKind() { return DetectorKind::BlazeFace; }

const char* toString(DetectorKind kind) {
  switch (kind) {
    case DetectorKind::Cascade: return "cascade";
    case DetectorKind::SkinPca: return "skin-pca";
    case DetectorKind::BlazeFace: return "blazeface";
  }
  return "?";
}

DetectorKind detectorKindFromString(const std::string& name) {
  for (DetectorKind k : {DetectorKind::Cascade, DetectorKind::SkinPca, DetectorKind::BlazeFace})
    if (name == toString(k)) return k;
  throw std::invalid_argument("unknown detector: " + name + " (cascade, skin-pca or blazeface)");
}

std::unique_ptr<FaceDetector> makeFaceDetector(DetectorKind kind) {
  switch (kind) {
    case DetectorKind::Cascade: return std::make_unique<CascadeFaceDetector>();
    case DetectorKind::SkinPca: return std::make_unique<SkinPcaFaceDetector>(SkinPcaFaceDetector::fromResources());
    case DetectorKind::BlazeFace: return std::make_unique<BlazeFaceDetector>();
  }
  throw DetectError("unknown detector kind");
}

std::filesystem::path detectResourceDir() { return resourceDir() / "detect"; }

std::filesystem::path opencvDataDir() {
  if (const char* env = std::getenv("FC_OPENCV_DATA_DIR"); env && *env) return env;
  return "/usr/share/opencv4";
}

}  // namespace fc
