#include "core/track/synthetic_evaluation.h"

#include <algorithm>

namespace fc {

CaseRun runSyntheticCase(HeadTracker& tracker, const SyntheticCase& c, const ProjectedFace& face,
                         const PinholeCamera& cam, const cv::Mat& background) {
  CaseRun run;
  PoseErrorAccumulator acc;
  const int n = int(c.truth.size());
  double preOcclusionSum = 0;
  int preOcclusionCount = 0, lastOccluded = -1;
  for (int k = 0; k < n; ++k) {
    const cv::Mat frame = renderSyntheticFrame(c, k, face, cam, background);
    const TrackResult r = k == 0 ? tracker.initialise(frame, faceBoxAt(face, c.truth[0], cam)) : tracker.track(frame);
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
    else if (lastOccluded < 0) preOcclusionSum += acc.lastRotationError(), ++preOcclusionCount;
  }
  run.stats = acc.stats();
  if (lastOccluded >= 0 && lastOccluded + 1 < n) {
    // Recovered = tracked again with the rotation error back within 1.5× the mean error
    // before the occluder came (at least 1°, so a perfect run is not held to zero).
    run.occluderLeavesAt = lastOccluded + 1;
    const double bound = std::max(1.0, 1.5 * preOcclusionSum / std::max(1, preOcclusionCount));
    for (int k = run.occluderLeavesAt; k < n; ++k)
      if (run.results[k].status != TrackStatus::Lost && run.rotationError[k] <= bound) {
        run.framesToRecover = k - run.occluderLeavesAt;
        break;
      }
  }
  return run;
}

}  // namespace fc
