#include "core/track/synthetic_evaluation.h"

#include <algorithm>

namespace fc {

namespace {

// One loop for both starts: `initialise` is called on frame 0.
CaseRun runFrom(HeadTracker& tracker, const SyntheticCase& c, const ProjectedFace& face, const PinholeCamera& cam,
                const cv::Mat& background, const std::function<TrackResult(const cv::Mat&)>& initialise) {
  CaseRun run;
  PoseErrorAccumulator acc;
  const int n = int(c.truth.size());
  int lastOccluded = -1;
  for (int k = 0; k < n; ++k) {
    const cv::Mat frame = renderSyntheticFrame(c, k, face, cam, background);
    const TrackResult r = k == 0 ? initialise(frame) : tracker.track(frame);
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

}  // namespace

CaseRun runSyntheticCase(HeadTracker& tracker, const SyntheticCase& c, const ProjectedFace& face,
                         const PinholeCamera& cam, const cv::Mat& background,
                         const std::optional<cv::Rect>& firstBox) {
  const cv::Rect box = firstBox ? *firstBox : faceBoxAt(face, c.truth[0], cam);
  return runFrom(tracker, c, face, cam, background, [&](const cv::Mat& f) { return tracker.initialise(f, box); });
}

CaseRun runSyntheticCase(HeadTracker& tracker, const SyntheticCase& c, const ProjectedFace& face,
                         const PinholeCamera& cam, const cv::Mat& background, const CylinderFit& start) {
  return runFrom(tracker, c, face, cam, background, [&](const cv::Mat& f) { return tracker.initialise(f, start); });
}

}  // namespace fc
