#pragma once
// Measuring detection and feature-point initialisation on annotated real faces (dlib's
// examples): detection rate, false positives, and point errors normalised by the
// ground-truth inter-ocular (outer eye corner) distance. Used by tests/detect, the
// `facecloner detect eval` command and docs/detection.md, so all three report the same thing.

#include <functional>
#include <vector>

#include "core/detect/dlib_landmarks_xml.h"
#include "core/detect/face_detector.h"
#include "core/detect/feature_point_init.h"

namespace fc {

struct FaceEvaluation {
  cv::Rect truthBox;
  bool detected = false;
  bool frontal = false;            // nose tip within 10% of the IOD of the eyes' midpoint (x)
  bool eyesFound = false;         // image evidence placed the eyes (eye cascade, keypoints or the landmark network)
  std::vector<double> pointError;  // 16, normalised by IOD (only if detected)
  std::vector<float> confidence;   // 16, initFeaturePoints' confidence (only if detected)
};

struct LandmarkEvaluation {
  std::vector<FaceEvaluation> faces;
  int falsePositives = 0;  // detections matching no annotated face
  int images = 0;

  int detectedCount() const;
  double detectionRate() const;
  // Over detected faces (frontal only if `frontalOnly`): the mean of the 12 major points'
  // errors, the per-point mean (16), and the worst single point error.
  double meanError(bool frontalOnly = false) const;
  std::vector<double> meanErrorPerPoint(bool frontalOnly = false) const;
  double worstError(bool frontalOnly = false) const;
  // Does confidence mean something? The 12 major points' mean error at or above
  // `threshold` and below it, and how many points each side has.
  struct ConfidenceSplit {
    double meanAbove = 0, meanBelow = 0;
    int above = 0, below = 0;
  };
  ConfidenceSplit errorByConfidence(float threshold) const;
};

// A detection matches a truth box when its centre lies inside the truth box and the sizes
// are within a factor of two (the detectors' box conventions differ from dlib's).
bool matchesTruth(const cv::Rect2f& detection, const cv::Rect& truth);

// The calibrations' walk over annotated photos: each image read (DetectError if unreadable)
// and detected once, then `use` is called for every usable face (68 points, not ignored)
// with the first detection that matches it and that `accept` (if given) takes.
using MatchedFaceUse = std::function<void(const cv::Mat& bgr, const AnnotatedFace& truth, const FaceCandidate& detection)>;
void forEachMatchedFace(const std::vector<AnnotatedImage>& images, FaceDetector& detector, const MatchedFaceUse& use,
                        const std::function<bool(const FaceCandidate&)>& accept = {});

LandmarkEvaluation evaluateLandmarks(const std::vector<AnnotatedImage>& images, FaceDetector& detector,
                                     const FeatureInitOptions& options = {});

}  // namespace fc
