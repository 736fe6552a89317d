#pragma once
// Per-point offsets for the landmark network's 16 feature points: the mean of (annotation −
// network) over dlib's *training* faces, in the face frame of the network's own points
// (face_frame.h: eye centres at (∓0.5, 0)), left–right symmetrised. They take out the
// systematic part of the difference between the network's landmark convention (its training
// annotations) and dlib's iBUG annotations, e.g. where on the brow a brow point sits.
// 32 numbers in resources/detect/cnn_point_offsets.yml, written by `facecloner detect train
// --dlib-training …`; absent, no offsets are applied.

#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

#include "core/detect/cnn_landmarks.h"
#include "core/detect/dlib_landmarks_xml.h"
#include "core/detect/face_detector.h"

namespace fc {

struct CnnPointOffsets {
  std::vector<cv::Point2f> offsets;  // 16, extendedFeaturePoints() order, face units
  int faces = 0;                     // training faces averaged over

  // resources/detect/cnn_point_offsets.yml; nullptr if the file is not there. Cached.
  static const CnnPointOffsets* current();
  void save(const std::filesystem::path& file) const;
  static CnnPointOffsets load(const std::filesystem::path& file);  // throws DetectError

  // Moves the 16 points (image pixels) by the offsets, in the frame of those points.
  void apply(std::vector<cv::Point2f>& points) const;
};

// The offsets from annotated faces: the network's points (without offsets) on each face the
// detector finds, against the annotation, run with `options` (their applyOffsets ignored).
// Throws DetectError if the network's model file is missing or no annotated face is found.
CnnPointOffsets calibrateCnnPointOffsets(const std::vector<AnnotatedImage>& images, FaceDetector& detector,
                                         const CnnLandmarkOptions& options = {});

}  // namespace fc
