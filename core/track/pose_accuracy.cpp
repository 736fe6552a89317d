#include "core/track/pose_accuracy.h"

#include <algorithm>
#include <cmath>

namespace fc {
namespace {
double angleDiff(double a, double b) {
  double d = std::fmod(a - b + 540.0, 360.0) - 180.0;
  return std::abs(d);
}
}  // namespace

void PoseErrorAccumulator::add(const HeadPose& truth, const TrackResult& est) {
  if (!started_) {
    started_ = true;
    truth0_ = truth;
    est0_ = est.pose;
    originInTruthHead_ = truth.inverse().apply(est.pose.translation);
  }
  ++frames_;
  if (est.status == TrackStatus::Lost) {
    ++lost_;
    return;
  }
  HeadPose t, e;
  t.rotation = truth.rotation * truth0_.rotation.conjugate();
  e.rotation = est.pose.rotation * est0_.rotation.conjugate();
  const EulerDeg et = t.euler(), ee = e.euler();
  const double errs[5] = {angleDiff(ee.yaw, et.yaw), angleDiff(ee.pitch, et.pitch), angleDiff(ee.roll, et.roll),
                          rotationErrorDeg(t, e), (est.pose.translation - truth.apply(originInTruthHead_)).norm()};
  for (int i = 0; i < 5; ++i) sum_[i] += errs[i], max_[i] = std::max(max_[i], errs[i]);
  ++measured_;
  lastRot_ = errs[3];
  lastTrans_ = errs[4];
}

PoseErrorStats PoseErrorAccumulator::stats() const {
  PoseErrorStats s;
  s.frames = frames_;
  s.lostFrames = lost_;
  const double n = std::max(1, measured_);
  s.meanYaw = sum_[0] / n, s.meanPitch = sum_[1] / n, s.meanRoll = sum_[2] / n;
  s.meanRotation = sum_[3] / n, s.meanTranslation = sum_[4] / n;
  s.maxYaw = max_[0], s.maxPitch = max_[1], s.maxRoll = max_[2], s.maxRotation = max_[3], s.maxTranslation = max_[4];
  s.finalRotation = lastRot_;
  return s;
}

int framesToRecover(const std::vector<double>& err, const std::vector<bool>& lost,
                    const std::vector<bool>& occluded) {
  const int n = int(std::min({err.size(), lost.size(), occluded.size()}));
  int lastOccluded = -1;
  double preSum = 0;
  int preCount = 0;
  for (int k = 0; k < n; ++k) {
    if (occluded[k]) lastOccluded = k;
    else if (lastOccluded < 0 && !lost[k]) preSum += err[k], ++preCount;
  }
  if (lastOccluded < 0 || lastOccluded + 1 >= n) return -1;
  const double bound = std::max(1.0, 1.5 * preSum / std::max(1, preCount));
  for (int k = lastOccluded + 1; k < n; ++k)
    if (!lost[k] && err[k] <= bound) return k - (lastOccluded + 1);
  return -1;
}

}  // namespace fc
