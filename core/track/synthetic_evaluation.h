#pragma once
// Runs a tracker over a synthetic case (synthetic_face_sequence.h) and measures it: the
// figures of the accuracy table, plus the per-frame errors for plots and the frames the
// tracker needs to be accurate again after the occluder leaves.

#include "core/track/head_tracker.h"
#include "core/track/pose_accuracy.h"
#include "core/track/synthetic_face_sequence.h"

#include <functional>
#include <optional>
#include <vector>

namespace fc {

struct CaseRun {
  PoseErrorStats stats;
  std::vector<TrackResult> results;     // frame 0 = initialise()'s result
  std::vector<double> rotationError;    // degrees per frame (last good value on lost frames)
  std::vector<EulerDeg> estimated, truth;  // relative to frame 0, per frame
  int occludedFrames = 0;               // frames the tracker flagged occluded
  int occluderLeavesAt = -1;            // first frame after the occluder (occluder case)
  int framesToRecover = -1;             // frames after that until the error is back (see .cpp)
};

// firstBox: the face box the tracker starts from (e.g. a face detector's on frame 0);
// default: the projected mesh's bounding box (faceBoxAt).
CaseRun runSyntheticCase(HeadTracker& tracker, const SyntheticCase& c, const ProjectedFace& face,
                         const PinholeCamera& cam, const cv::Mat& background,
                         const std::optional<cv::Rect>& firstBox = std::nullopt);
// The same from a given starting cylinder (e.g. initialCylinder of a detector's face on
// frame 0, as `facecloner track` starts).
CaseRun runSyntheticCase(HeadTracker& tracker, const SyntheticCase& c, const ProjectedFace& face,
                         const PinholeCamera& cam, const cv::Mat& background, const CylinderFit& start);

}  // namespace fc
