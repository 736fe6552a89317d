#pragma once
// The feature-point mean shape relative to a detector's own face keypoints (BlazeFace: eyes,
// nose tip, mouth centre), for stage 2 of initFeaturePoints: a least-squares similarity
// taking the mean keypoints onto the detected ones places the 16 points far better than a
// face box does, because the keypoints fix the face's scale, tilt and position directly.
//
// Units ("keypoint units"): the frame in which the detector's right-eye keypoint is at
// (−0.5, 0) and its left-eye keypoint at (+0.5, 0), y down — fc::FaceFrame's convention,
// built from the keypoints instead of the feature points.

#include <array>
#include <complex>
#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

namespace fc {

struct KeypointShape {
  std::vector<cv::Point2f> points;   // 16, extendedFeaturePoints() order, keypoint units
  std::array<cv::Point2f, 4> keypoints{};  // mean right eye, left eye, nose tip, mouth centre
  int faces = 0;                     // annotated faces it was averaged over

  // resources/detect/keypoint_shape.yml; nullptr if the file is not there. Cached.
  static const KeypointShape* current();
  void save(const std::filesystem::path& file) const;
  static KeypointShape load(const std::filesystem::path& file);  // throws DetectError
};

// The 16 points placed by the similarity that best maps shape.keypoints onto `detected`
// (at least the first 4 BlazeFace keypoints, image pixels), averaged with the least-squares
// affine fit, in image pixels; the 4 mouth points keep their mean offset from the mouth
// keypoint (rotated and scaled by the similarity).
std::vector<cv::Point2f> placeKeypointShape(const KeypointShape& shape, const std::vector<cv::Point2f>& detected);

// The least-squares similarity (rotation, uniform scale, shift) w ≈ a·z + b between two
// point lists, as complex numbers. Hand-written: cv::estimateAffinePartial2D always runs a
// robust (RANSAC/LMedS) search, which with 4 exact-count correspondences only adds noise;
// the closed form is four sums.
struct Similarity {
  std::complex<double> a{1, 0}, b{0, 0};
  static Similarity fit(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to);
  cv::Point2f operator()(const cv::Point2f& p) const;
};

}  // namespace fc
