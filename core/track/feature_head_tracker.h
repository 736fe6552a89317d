#pragma once
// The feature-based baseline of the paper's Fig. 8: corners (goodFeaturesToTrack) in the
// face box, back-projected onto a generic head model, followed by pyramidal Lucas–Kanade
// (calcOpticalFlowPyrLK, forward–backward checked) and the pose from solvePnPRansac.
// The generic model is the same cylinder the CHM tracker fits, so a comparison of the two
// measures the method (sparse features + PnP vs. dense registration), not the head shape.
// All of it is OpenCV; only the bookkeeping is here.

#include "core/track/head_tracker.h"

#include <vector>

namespace fc {

struct FeatureOptions {
  double faceWidthMm = 150;
  double boxWidthShare = kDetectorBoxCylinderShare;  // the same generic model as the CHM tracker
  int maxCorners = 150;
  double minDistancePx = 5;
  double fbMaxErrorPx = 1.0;     // forward–backward LK disagreement that drops a point
  double ransacReprojPx = 2.0;
  int minInliers = 10;           // fewer: lost
  double reseedBelow = 0.6;      // re-detect corners when fewer than this share of maxCorners survive
  double minFacing = 0.3;        // back-project only where the model faces the camera
};

class FeatureHeadTracker : public HeadTracker {
 public:
  explicit FeatureHeadTracker(const PinholeCamera& camera, FeatureOptions options = {});

  TrackResult initialise(const cv::Mat& frame, const cv::Rect& faceBox) override;
  TrackResult initialise(const cv::Mat& frame, const CylinderFit& start) override;
  TrackResult track(const cv::Mat& frame) override;
  void setRedetector(FaceRedetector redetect) override { redetect_ = std::move(redetect); }
  const CylinderModel& cylinder() const override { return cylinder_; }
  const PinholeCamera& camera() const override { return camera_; }
  std::string name() const override { return "features"; }

 private:
  // Detects corners in the projected face region and ties them to model points at pose_.
  void seed(const cv::Mat& gray, int wanted);

  PinholeCamera camera_;
  FeatureOptions opt_;
  CylinderModel cylinder_;
  HeadPose pose_;
  cv::Mat prevGray_;
  std::vector<cv::Point2f> points_;
  std::vector<cv::Point3f> model_;  // head frame, parallel to points_
  bool lost_ = true;
  bool initialised_ = false;
  FaceRedetector redetect_;
};

}  // namespace fc
