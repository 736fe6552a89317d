#pragma once
// Feature-point initialisation by the 68-point landmark network (landmark_net.h): the
// alternative to the geometric stages (proportions, keypoints, templates, lip colour) behind
// initFeaturePoints, chosen by FeatureInitOptions::landmarks.
//
//   1. crop: a square around the detector's box (its framing is the cascade's, see
//      FaceCandidate::box), scaled and shifted to the framing the network was trained on,
//      turned about its centre so the detector's eye keypoints (BlazeFace) are level (and,
//      when the network's own eyes then still sit ≥ 10° off level, once more by those);
//   2. the network on the crop, and on its mirror image (the mirrored result renumbered),
//      averaged: the two disagree most where the network is unsure, which gives each
//      point its confidence;
//   3. optionally (off by default) a second pass on a square re-cropped around the first
//      pass's 68 points, to depend less on the detector's box;
//   4. per-point offsets (cnn_point_offsets.h) on the 16 feature points.
// Crop factors and offsets were chosen on dlib's training faces (docs/detection.md).

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "core/detect/face_detector.h"
#include "core/detect/feature_point_init.h"

namespace fc {

struct CnnLandmarkOptions {
  bool mirror = true;      // also run the mirrored crop (average + confidence); 2× the cost
  // Re-crop on the first pass's points and run again. Off by default: with the offsets in
  // place, dlib's training faces measured 4.6 % with it against 4.5 % without, for twice the time.
  bool secondPass = false;
  // Move the 16 points by the per-point offsets calibrated on dlib's training faces
  // (cnn_point_offsets.h), when that file is there.
  bool applyOffsets = true;
  // Turn the crop so the detector's eye keypoints are level (only with keypoints: BlazeFace;
  // the cascade and skin-PCA detectors give none, their crop stays axis-aligned). Free: the
  // turn is part of the crop's warp.
  bool levelEyes = true;
  // With levelEyes: when the levelled pass's own eye line is still this many degrees or more
  // off level (the keypoints' angle was wrong), one more pass levelled by the network's eyes.
  // It fired on 2 of the 20 detections in dlib's training photos, so it costs a pass rarely;
  // ≤ 0 never (docs/detection.md).
  double relevelDegrees = 10;
};

struct CnnLandmarks {
  std::vector<cv::Point2f> ibug;      // 68, image pixels, iBUG order (index 0 = iBUG 1)
  std::vector<float> disagreement;    // 68, |plain − mirrored| / eye distance (0 without mirror)
};

// The network's 68 points for one detected face; std::nullopt if the model file is missing
// or the box is empty (under a pixel).
// Throws DetectError if the model file is there but unreadable.
std::optional<CnnLandmarks> cnnLandmarks(const cv::Mat& bgr, const FaceCandidate& face,
                                         const CnnLandmarkOptions& options = {});

// The 16 feature points (extendedFeaturePoints() order) from cnnLandmarks, with a confidence
// per point from the mirror disagreement; std::nullopt if the model file is missing.
std::optional<FeaturePoints2D> cnnFeaturePoints(const cv::Mat& bgr, const FaceCandidate& face,
                                                const CnnLandmarkOptions& options = {});

// Step 1's turn: the angle (radians, image y down) of the line from the face's right eye to
// its left in the detector's keypoints; 0 without keypoints.
double eyeLineRoll(const FaceCandidate& face);

// Step 1's square from a detector box, and step 3's from 68 points (image pixels).
cv::Rect2f landmarkCropFromBox(const cv::Rect2f& box);
cv::Rect2f landmarkCropFromPoints(const std::vector<cv::Point2f>& ibug68);

}  // namespace fc
