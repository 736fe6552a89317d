#pragma once
// Feature-point initialisation (paper §2): the 12 major MPEG-4 points (and the 4 eyelid
// points) placed in a detected face box, so tracking starts without a click.
//
// With LandmarkMethod::Cnn (cnn_landmarks.h) a 68-point landmark network places them;
// otherwise, geometric stages: (1) a mean shape (standard face proportions in face-box units, calibrated on
// annotated faces: core/detect/mean_shape.h) is laid into the box; (2) the eyes found by
// OpenCV's eye cascade fix the scale, rotation and position of the shape; (3) local image
// evidence (core/detect/local_refinement.h: each part matched against its template in a
// pose-normalised crop) moves the parts. Each point carries a confidence saying which evidence placed it.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "core/detect/face_detector.h"
#include "core/features/feature_points.h"

namespace fc {

struct FeaturePoints2D {
  // Image positions in pixels, in fc::extendedFeaturePoints() order: the 12 major points
  // (indices 0..11) then the eyelid points 3.2, 3.1, 3.4, 3.3 (12..15).
  std::vector<cv::Point2f> points;
  // Per point, in (0, 1]. Landmark network: 1 / (1 + (d / 0.05)²), d = disagreement of the
  // plain and mirrored crops in eye distances (cnn_landmarks.h). Geometric stages: 0.3 from face proportions alone, +0.3 when the eye cascade
  // or the detector's keypoints aligned the shape, +0.2 when the point's own part matched its template (eyes, mouth,
  // brows), +0.1 for the mouth points when the lip colour found the lips; mouth points carry
  // 0.2 less (they vary most).
  std::vector<float> confidence;
  bool eyesFound = false;  // the eye cascade found both eyes and they fixed the shape
  bool keypointsAligned = false;  // the detector's own keypoints fixed the shape (BlazeFace)
  bool landmarkNet = false;       // placed by the 68-point landmark network (cnn_landmarks.h)
};

// How the points are placed: the landmark network (cnn_landmarks.h) or the geometric stages
// below (proportions, keypoints / eye cascade, templates, lip colour). The default is
// whichever measured better on dlib's training faces (docs/detection.md).
enum class LandmarkMethod { Geometric, Cnn };
LandmarkMethod defaultLandmarkMethod();
const char* toString(LandmarkMethod method);  // "geometric", "cnn"
// The inverse of toString; throws std::invalid_argument for an unknown name.
LandmarkMethod landmarkMethodFromString(const std::string& name);

struct FeatureInitOptions {
  // Cnn falls back to the geometric stages when the network's model file is missing.
  LandmarkMethod landmarks = defaultLandmarkMethod();
  bool cnnMirror = true;      // landmark network: also the mirrored crop (confidence)
  bool cnnSecondPass = false;  // landmark network: re-crop on the first pass's points (2× the time)
  bool cnnLevelEyes = true;   // landmark network: crop turned so the detector's eye keypoints are level
  bool cnnRelevel = true;     // landmark network: a second pass levelled by its own eyes when the keypoints' turn was ≥ 10° off
  // Stage 2 with a detector that regresses keypoints (BlazeFace): the keypoint mean shape
  // (keypoint_shape.h) is fitted to them, and the eye cascade is not run.
  bool useKeypoints = true;
  bool useEyeAlignment = true;  // stage 2: eye cascade → similarity alignment of the shape
  // Stage 3, per part: template search (local_refinement.h). Brows are off by default: on
  // the dlib faces their search made the brow points worse (docs/detection.md).
  bool refineEyes = true;
  bool refineMouth = true;
  bool refineBrows = false;
  // Stage 4: the mouth points from lip colour (lip_colour.h), colour images only.
  bool lipColour = true;
};

// `box` as returned by FaceDetector::detect. Throws fc::DetectError if the eye cascade
// cannot be read (only when useEyeAlignment is on).
FeaturePoints2D initFeaturePoints(const cv::Mat& bgr, const cv::Rect2f& box,
                                  const FeatureInitOptions& options = {});
// The same from a detection: its keypoints, when it has them, align the shape (stage 2).
FeaturePoints2D initFeaturePoints(const cv::Mat& bgr, const FaceCandidate& face,
                                  const FeatureInitOptions& options = {});

// Stage 2's eye evidence: centres of the subject's right eye (image left) and left eye found
// by the eye cascade in the upper face, if a plausible pair is there. Throws DetectError if
// the eye cascade cannot be read. `grey` is the whole 8-bit grey image.
std::optional<std::pair<cv::Point2f, cv::Point2f>> findEyeCentres(const cv::Mat& grey, const cv::Rect2f& box);

// Inter-ocular distance of a point set (outer eye corners 3.12 – 3.7), for normalised errors.
float interOcularDistance(const std::vector<cv::Point2f>& points);

}  // namespace fc
