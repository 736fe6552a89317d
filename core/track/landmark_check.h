#pragma once
// The pieces of the trackers' landmark check (head_tracker.h, LandmarkCheck): the check the
// trackers are given by default (the landmark network's points → landmark_pose.h), and the
// disagreement measure, shared by every tracker that checks.

#include "core/track/head_tracker.h"

#include <Eigen/Core>

#include <limits>
#include <vector>

namespace fc {

// The default check: the default face detector on the frame (the detection nearest the
// expected face, within half its width, else "no face there"), the 68-point landmark network
// (core/detect cnn_landmarks, one plain pass) in that detection, then landmarkPose() with the
// default model. The detector's own crop matters: the first frame's box moved with the
// tracker's pose framed turned faces 40–60 px off at 30–40° of yaw, and the landmark pose read
// 42° for 30°; from the detection it reads 28° (scratch measurement on a training face).
// Its measurePose is empty (no check) when the detector, the network or the model is missing.
LandmarkCheck landmarkNetworkCheck(const FaceCandidate& face, const PinholeCamera& cam);

// What a tracker keeps from the first frame to run the check later.
struct LandmarkCheckState {
  HeadPose firstTracked;                 // the tracker's first pose
  std::optional<HeadPose> firstMeasured; // the check's measured pose on the first frame
  std::vector<Eigen::Vector3d> anchors;  // head-frame points on the surface inside the first face box ...
  std::vector<cv::Point2f> anchorPixels; // ... and where they were on the first frame
  bool active() const { return firstMeasured.has_value() && anchors.size() >= 3; }
};
// firstMeasured: the check's measurement of the first frame when the caller already has it
// (nullopt: measured here).
LandmarkCheckState startLandmarkCheck(const LandmarkCheck& check, const cv::Mat& firstFrame,
                                      const CylinderModel& surface, const HeadPose& firstPose, const PinholeCamera& cam,
                                      const std::optional<LandmarkMeasurement>& firstMeasured = std::nullopt);

// The first frame's face moved to where `pose` puts it: the similarity (Umeyama) that takes
// the anchors' first pixels to their projections at `pose`, applied to its box and keypoints.
FaceCandidate movedFace(const LandmarkCheck& check, const LandmarkCheckState& state, const HeadPose& pose,
                        const PinholeCamera& cam);

// A measured pose rebased onto the tracker's first pose: the measured rotation relative to
// the first measurement, applied to the tracker's first rotation; translation from `fallback`.
HeadPose rebasedPose(const LandmarkCheckState& state, const HeadPose& measured, const HeadPose& fallback);

struct LandmarkVerdict {
  bool checked = false;     // false: nothing to say (no check, the face mostly outside the image)
  bool faceFound = true;    // false: no face where the tracker puts it
  double disagreementDeg = std::numeric_limits<double>::quiet_NaN();  // tracker vs measured rotation
  double measuredAngleDeg = std::numeric_limits<double>::quiet_NaN(); // measured rotation from the first frame
  double trackedAngleDeg = std::numeric_limits<double>::quiet_NaN();  // the tracker's, the same way
  bool wrong(const LandmarkCheck& c, bool recovery = false, bool suspect = false) const {
    return c.judgesWrong(disagreementDeg, measuredAngleDeg, trackedAngleDeg, recovery, suspect);
  }
  std::optional<HeadPose> measured;  // rebased (see rebasedPose), when measured
};
// The check at the tracker's `pose` on `frame`.
LandmarkVerdict checkLandmarks(const LandmarkCheck& check, const LandmarkCheckState& state, const HeadPose& pose,
                               const PinholeCamera& cam, const cv::Mat& frame);

}  // namespace fc
