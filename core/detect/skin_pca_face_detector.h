#pragma once
// The paper's detector: skin-colour candidate regions (SkinModel + findSkinRegions), then the
// exact face inside each by template matching against the PCA average face (AverageFace):
// a multi-scale window search keeps the windows PCA reconstructs best, and rejects all of
// them when even the best is above the average face's reject threshold (not a face).

#include "core/detect/average_face.h"
#include "core/detect/face_detector.h"
#include "core/detect/skin_regions.h"

namespace fc {

class SkinPcaFaceDetector : public FaceDetector {
 public:
  SkinPcaFaceDetector(SkinModel skin, AverageFace face);
  // From detectResourceDir(): skin_model.yml and average_face.yml.
  static SkinPcaFaceDetector fromResources();

  std::vector<FaceCandidate> detect(const cv::Mat& bgr) override;
  DetectorKind kind() const override { return DetectorKind::SkinPca; }

  // The search runs on a copy whose longer side is at most this (speed; faces the tracker
  // needs are large). Boxes are returned in full-image pixels.
  int workingSize = 320;
  int maxRegions = 4;  // largest skin regions searched
  SkinRegionOptions regionOptions;

  const SkinModel& skinModel() const { return skin_; }
  const AverageFace& averageFace() const { return face_; }

 private:
  SkinModel skin_;
  AverageFace face_;
};

}  // namespace fc
