#include "core/track/synthetic_evaluation.h"

#include <algorithm>

namespace fc {

CaseRun runSyntheticCase(HeadTracker& tracker, const SyntheticCase& c, const ProjectedFace& face,
                         const PinholeCamera& cam, const cv::Mat& background,
                         const std::optional<cv::Rect>& firstBox) {
  CaseRun run;
  PoseErrorAccumulator acc;
  const int n = int(c.truth.size());
  int lastOccluded = -1;
  for (int k = 0; k < n; ++k) {
    const cv::Mat frame = renderSyntheticFrame(c, k, face, cam, background);
    const TrackResult r = k == 0 ? tracker.initialise(frame, firstBox ? *firstBox : faceBoxAt(face, c.truth[0], cam)) : tracker.track(frame);
    acc.add(c.truth[k], r);
    run.results.push_back(r);
    run.rotationError.push_back(acc.lastRotationError());
    run.occludedFrames += r.occluded;
    HeadPose t, e;
    t.rotation = c.truth[k].rotation * c.truth[0].rotation.conjugate();
    e.rotation = r.pose.rotation * run.results[0].pose.rotation.conjugate();
    run.truth.push_back(t.euler());
    run.estimated.push_back(e.euler());
    if (c.occluder[k].area() > 0) lastOccluded = k;
  }
  run.stats = acc.stats();
  std::vector<bool> lost, occluded;
  for (int k = 0; k < n; ++k) {
    lost.push_back(run.results[k].status == TrackStatus::Lost);
    occluded.push_back(c.occluder[k].area() > 0);
  }
  if (lastOccluded >= 0 && lastOccluded + 1 < n) run.occluderLeavesAt = lastOccluded + 1;
  run.framesToRecover = framesToRecover(run.rotationError, lost, occluded);
  return run;
}

}  // namespace fc
