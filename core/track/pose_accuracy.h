#pragma once
// Tracker accuracy against ground truth: the figures of the accuracy table.
// Both pose lists are head → camera. Rotations are compared relative to each list's first
// frame (a tracker's head frame is only defined up to its first pose). Translation is
// compared for the point the tracker calls the head centre (its cylinder centre): where the
// true motion takes that point against where the tracker puts it, so a tracker is not
// blamed for choosing a different origin than the renderer.

#include "core/pose/head_pose.h"
#include "core/track/head_tracker.h"

#include <vector>

namespace fc {

struct PoseErrorStats {
  int frames = 0;
  int lostFrames = 0;                        // status lost (excluded from the error figures)
  double meanYaw = 0, meanPitch = 0, meanRoll = 0;  // mean |error|, degrees
  double maxYaw = 0, maxPitch = 0, maxRoll = 0;
  double meanRotation = 0, maxRotation = 0;  // angle of the relative rotation error, degrees
  double meanTranslation = 0, maxTranslation = 0;  // mm
  double finalRotation = 0;                  // at the last frame (drift when it returns to start)
};

class PoseErrorAccumulator {
 public:
  // Frame k: the true pose and the tracker's result. The first call fixes the references.
  void add(const HeadPose& truth, const TrackResult& estimate);
  PoseErrorStats stats() const;
  // Errors of the most recent frame (degrees, mm).
  double lastRotationError() const { return lastRot_; }
  double lastTranslationError() const { return lastTrans_; }

 private:
  bool started_ = false;
  HeadPose truth0_, est0_;
  Eigen::Vector3d originInTruthHead_ = Eigen::Vector3d::Zero();
  int frames_ = 0, lost_ = 0, measured_ = 0;
  double sum_[5] = {0, 0, 0, 0, 0}, max_[5] = {0, 0, 0, 0, 0};  // yaw pitch roll rot trans
  double lastRot_ = 0, lastTrans_ = 0;
};

// Frames after the occluder has left (the first frame after the last occluded one) until
// the tracker is tracking again with the rotation error back within 1.5× its mean before
// the occluder came (at least 1°, so a perfect run is not held to zero). -1: never, or no
// occluder with frames after it. The three vectors are per frame, the same length.
int framesToRecover(const std::vector<double>& rotationErrorDeg, const std::vector<bool>& lost,
                    const std::vector<bool>& occluded);

}  // namespace fc
