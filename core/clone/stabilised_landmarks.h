#pragma once
// A per-frame measurement of the feature points by core/detect's 68-point landmark network,
// run on the pose-stabilised face image (stabilised_face.h), so its points come out in the
// same pixels LK tracks in and the network always sees an upright, head-motion-free face.
//
// Why (issue 17): LK, anchored to the neutral template, under-reads motion that changes the
// appearance (an opening mouth shows its dark interior, a closing lid hides the eye): gains
// 0.1–0.8 on the population faces. The network reads each frame on its own, so it does not
// lose large motions, but it jitters and pulls toward its mean face; landmark_fusion.h joins
// the two.
//
// The crop is fixed at neutral: a first pass on the face box's square, then the square around
// that pass's 68 points (landmarkCropFromPoints), turned so the neutral eye line is level.
// Fixed because the stabilised frame does not move with the head; re-framing per frame would
// move the points by the network's framing habits instead of the face.

#include "core/detect/landmark_net.h"

#include <opencv2/core.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace fc {

class StabilisedLandmarks {
 public:
  // Whether the network's model file is there (without it there is no measurement).
  static bool available();

  // Loads the network (its first pass sets it up: hundreds of ms, so one per analyser, kept
  // across the faces it starts on). Throws DetectError if the model is there but unreadable.
  explicit StabilisedLandmarks(bool mirror);

  // A new neutral frame: neutral is the stabilised neutral image, faceBox the face box in its
  // pixels, neutralPoints the feature points there (extendedFeaturePoints() order; the outer
  // eye corners set the roll). Fixes the crop.
  void setNeutral(const cv::Mat& neutral, const cv::Rect2f& faceBox, const std::vector<cv::Point2f>& neutralPoints);

  // The feature points (extendedFeaturePoints() order) the network finds in a stabilised
  // image, and per point its plain/mirrored disagreement in IODs (0 without the mirror).
  // The eyelid points are the mean of the network's two points on that lid, which is where
  // the lid's middle is (one of them alone sits a sixth of the eye off it).
  struct Reading {
    std::vector<cv::Point2f> points;
    std::vector<float> disagreement;
  };
  Reading read(const cv::Mat& stabilised);

  const cv::Rect2f& crop() const { return crop_; }

 private:
  std::unique_ptr<LandmarkNet68> net_;
  cv::Rect2f crop_;
  double roll_ = 0;
  bool mirror_ = false;
};

}  // namespace fc
