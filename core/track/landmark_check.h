#pragma once
// The pieces of the trackers' landmark check (head_tracker.h, LandmarkCheck): the check the
// trackers are given by default (the landmark network's points → landmark_pose.h), and the
// disagreement measure, shared by every tracker that checks.

#include "core/track/head_tracker.h"

#include <Eigen/Core>

#include <vector>

namespace fc {

// The default check: the 68-point landmark network (core/detect cnn_landmarks) on the face
// moved along with the pose, then landmarkPose() with the default model. Its measurePose is
// empty (no check) when the network or the model file is missing.
LandmarkCheck landmarkNetworkCheck(const FaceCandidate& face, const PinholeCamera& cam);

// What a tracker keeps from the first frame to run the check later.
struct LandmarkCheckState {
  HeadPose firstTracked;                 // the tracker's first pose
  std::optional<HeadPose> firstMeasured; // the check's measurement on the first frame
  std::vector<Eigen::Vector3d> anchors;  // head-frame points on the surface inside the first face box ...
  std::vector<cv::Point2f> anchorPixels; // ... and where they were on the first frame
  bool active() const { return firstMeasured.has_value() && anchors.size() >= 3; }
};
LandmarkCheckState startLandmarkCheck(const LandmarkCheck& check, const cv::Mat& firstFrame,
                                      const CylinderModel& surface, const HeadPose& firstPose, const PinholeCamera& cam);

// The first frame's face moved to where `pose` puts it: the similarity (Umeyama) that takes
// the anchors' first pixels to their projections at `pose`, applied to its box and keypoints.
FaceCandidate movedFace(const LandmarkCheck& check, const LandmarkCheckState& state, const HeadPose& pose,
                        const PinholeCamera& cam);

// The measured rotation relative to the first frame, rebased onto the tracker's first pose:
// the rotation the tracker should report (translation left as in `fallback`).
std::optional<HeadPose> measuredTrackerPose(const LandmarkCheck& check, const LandmarkCheckState& state,
                                            const cv::Mat& frame, const FaceCandidate& around, const HeadPose& fallback);

// Angle (degrees) between the tracker's rotation relative to its first pose and the
// measured one relative to the first measurement, at `pose` on `frame`. NaN when it cannot be
// measured (no face found, the face mostly outside the image).
double landmarkDisagreementDeg(const LandmarkCheck& check, const LandmarkCheckState& state, const HeadPose& pose,
                               const PinholeCamera& cam, const cv::Mat& frame);

}  // namespace fc
