#include "core/track/cylinder_head_tracker.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>

namespace fc {

CylinderHeadTracker::CylinderHeadTracker(const PinholeCamera& camera, ChmOptions options)
    : camera_(camera), opt_(std::move(options)) {}

void CylinderHeadTracker::adoptTemplate(const TrackingPyramid& pyr, const HeadPose& pose,
                                        const std::vector<cv::Point2f>& outliers) {
  cv::Mat exclude;
  if (!outliers.empty()) {
    // Each outlier stands for the template point spacing around it: block that much.
    exclude = cv::Mat::zeros(camera_.height, camera_.width, CV_8U);
    const int radius = 1 + int(std::sqrt(0.8 * projectedFaceRect(cylinder_, pose, camera_, 0).area() /
                                         std::max(1, opt_.templ.maxPointsPerLevel)));
    for (const auto& p : outliers) cv::circle(exclude, p, radius, cv::Scalar(255), cv::FILLED);
  }
  current_ = sampleCylinderTemplate(pyr, cylinder_, pose, opt_.templ, exclude);
  lastGood_ = current_;
}

TrackResult CylinderHeadTracker::initialise(const cv::Mat& frame, const cv::Rect& faceBox) {
  if (frame.empty() || faceBox.area() <= 0) throw std::invalid_argument("CHM: empty frame or face box");
  return initialise(frame, fitCylinderToFaceBox(faceBox, camera_, opt_.faceWidthMm, opt_.verticalCurvature, opt_.boxWidthShare));
}

TrackResult CylinderHeadTracker::initialise(const cv::Mat& frame, const CylinderFit& fit) {
  if (frame.empty() || fit.cylinder.radius <= 0 || fit.pose.translation.z() <= fit.cylinder.radius)
    throw std::invalid_argument("CHM: empty frame or a cylinder not in front of the camera");
  cylinder_ = fit.cylinder;
  pose_ = fit.pose;
  // The face's relief is the mean face looking at the camera; the first frame's face need
  // not (a camera above the screen sees every face pitched). The landmark pose measures how
  // it is turned, and the relief is turned with it; the tracker's frame stays the first
  // frame's (R = I), so every pose is still relative to it.
  std::optional<LandmarkMeasurement> firstMeasured;
  if (check_.measurePose) firstMeasured = check_.measurePose(frame, check_.start);
  if (opt_.orientRelief && cylinder_.relief && cylinder_.relief->face && firstMeasured && firstMeasured->pose &&
      rotationErrorDeg(*firstMeasured->pose, HeadPose{}) <= opt_.maxReliefTurnDeg)
    cylinder_.relief = std::make_shared<const FaceRelief>(orientedRelief(
        cylinder_.relief->face,
        firstMeasured->pose->R() * HeadPose::fromEuler(opt_.reliefMeasurementBias).R().transpose(),
        cylinder_.halfHeight / cylinder_.radius));
  const TrackingPyramid pyr =
      buildTrackingPyramid(frame, camera_, opt_.pyramidLevels, projectedFaceRect(cylinder_, pose_, camera_, 4), highPassPx());
  keyFrames_ = {sampleCylinderTemplate(pyr, cylinder_, pose_, opt_.templ)};
  if (keyFrames_[0].empty()) throw std::invalid_argument("CHM: the face box gives no template (outside the image?)");
  adoptTemplate(pyr, pose_);
  lost_ = false;
  initialised_ = true;
  updates_ = rollbacks_ = 0;
  lostFrames_ = noFaceChecks_ = 0;
  checkState_ =
      check_.measurePose ? startLandmarkCheck(check_, frame, cylinder_, pose_, camera_, firstMeasured) : LandmarkCheckState{};
  sinceCheck_ = 0;
  verifiedPose_ = pose_;
  verifiedTemplate_ = current_;
  TrackResult first;
  first.pose = pose_;
  first.status = TrackStatus::Tracked;
  first.quality = 1;
  return first;
}

TrackResult CylinderHeadTracker::track(const cv::Mat& frame) { return track(frame, toGray8(frame)); }

double CylinderHeadTracker::highPassPx() const {
  if (!(opt_.highPassFaceShare > 0)) return 0;
  const double z = std::max(1.0, pose_.translation.z());
  return opt_.highPassFaceShare * camera_.fx * 2 * cylinder_.radius / z;
}

TrackResult CylinderHeadTracker::track(const cv::Mat& frame, const cv::Mat& grey) {
  if (!initialised_) throw std::logic_error("CHM: track() before initialise()");
  if (lost_) return tryRecover(frame, grey);

  const TrackingPyramid pyr = buildTrackingPyramid(
      grey, camera_, opt_.pyramidLevels, projectedFaceRect(cylinder_, pose_, camera_, opt_.searchMarginPx), highPassPx());
  RegistrationResult reg = registerTemplate(current_, pyr, pose_, opt_.registration);

  if (reg.quality < opt_.occludedBelow) {
    // A bad match: often an occluder, which blurred into its surroundings at the coarse
    // levels pulls hardest there. Try again from the last pose on the fine levels only and
    // keep the better match.
    const RegistrationResult again = registerOnFineLevels(current_, pyr, pose_);
    if (again.quality > reg.quality) reg = again;
  }
  TrackResult out;
  if (reg.quality < opt_.lostBelow || reg.visibleFraction < opt_.minVisible) {
    lost_ = true;
    out.pose = pose_;
    out.status = TrackStatus::Lost;
    out.quality = reg.quality;
    return out;
  }
  out.status = TrackStatus::Tracked;
  out.quality = reg.quality;
  out.occluded = opt_.rollback && reg.quality < opt_.occludedBelow;

  // Re-registration against the key frame: its appearance carries no accumulated error,
  // so near its pose the pose is taken from it when it matches at least as well. Only the
  // finer levels: the frame-to-frame result is already within a pixel or two.
  double keyAngle = 0;
  const CylinderTemplate* key = &nearestKeyFrame(reg.pose, keyAngle);
  bool doubted = false;
  bool unrecognised = false;
  if (opt_.reregister && keyAngle < opt_.keyFrameMaxAngleDeg) {
    const RegistrationResult kr = registerOnFineLevels(*key, pyr, reg.pose);
    out.keyFrameQuality = kr.quality;
    out.keyFrameAngle = keyAngle;
    // The key frame does not recognise the face here (ChmOptions::keyFrameDoubtBelow). Only
    // within the key frames' spacing: where the chain of key frames holds, every pose is that
    // near one; beyond it the chain has broken because the surface fits the face badly at that
    // turn, and the key frame's match falls with the turn itself (the bare cylinder on the
    // astronaut: 0.61 at 27° of yaw), where only the dynamic template carries the tracking.
    const double doubtWithin = opt_.keyFrameSpacingDeg > 0 ? opt_.keyFrameSpacingDeg : opt_.keyFrameMaxAngleDeg;
    doubted = opt_.rollback && keyAngle <= doubtWithin && kr.visibleFraction >= opt_.minVisible &&
              kr.quality < opt_.keyFrameDoubtBelow;
    unrecognised = kr.visibleFraction >= opt_.minVisible && kr.quality < opt_.unrecognisedBelow;
    if (keyFrameTakesOver(kr, reg.quality)) {
      reg.pose = kr.pose;
      out.reregistered = true;
    }
  }
  pose_ = reg.pose;
  out.pose = pose_;
  if (checking()) out.fromVerifiedDeg = rotationErrorDeg(pose_, verifiedPose_);

  // The landmark check: every few frames, and on every frame that matched less well, that the
  // key frame doubts, or that turned far since the last check (where wrong locks start), the
  // rotation the face's own points give must agree with this pose's.
  bool verified = false;
  if (checking() && (++sinceCheck_ >= check_.everyFrames || out.occluded || doubted || reg.quality < check_.checkBelowQuality ||
                     rotationErrorDeg(pose_, verifiedPose_) > check_.checkAfterTurnDeg)) {
    sinceCheck_ = 0;
    const LandmarkVerdict v = checkLandmarks(check_, checkState_, pose_, camera_, frame);
    out.landmarkDisagreement = v.disagreementDeg;
    out.landmarkAngle = v.measuredAngleDeg;
    // Wrong: the face's own points give another rotation, or a frame that matched badly has
    // no face where the pose puts it (hidden by a hand: lost, not tracked), or no face is
    // there check after check while the pose says it faces the camera.
    noFaceChecks_ = v.checked && !v.faceFound ? noFaceChecks_ + 1 : 0;
    const bool noFace = v.checked && !v.faceFound &&
                        (out.occluded || unrecognised || (noFaceChecks_ >= check_.noFaceChecks &&
                                          rotationErrorDeg(pose_, checkState_.firstTracked) < check_.noFaceTurnDeg));
    const bool suspect = doubted || reg.quality < check_.checkBelowQuality;
    // The pose no longer explains the image: back to the last confirmed state, and lost
    // (recovery registers the key frames again and is checked too).
    // A face the key frame does not recognise (ChmOptions::unrecognisedBelow) is judged as a
    // recovery is: the turn does not widen the margin (the template may follow a hand).
    if (noFace || (v.checked && v.wrong(check_, /*recovery=*/unrecognised, suspect))) return loseToVerified(out);
    // Only a frame that matched cleanly confirms a pose: under a hand sliding in the
    // measurement itself is unreliable, so there it may only raise the alarm.
    verified = !out.occluded && !doubted && !unrecognised && reg.quality >= check_.checkBelowQuality && v.measured.has_value();
  }

  if (out.occluded || doubted) {
    current_ = lastGood_;  // the paper's rollback: this frame's region contains the occluder
    ++rollbacks_;
  } else if (opt_.dynamicTemplate) {
    adoptTemplate(pyr, pose_, opt_.excludeOutliers ? reg.outlierPixels : std::vector<cv::Point2f>{});
    ++updates_;
  }
  if (out.reregistered && !out.occluded && !doubted && opt_.keyFrameSpacingDeg > 0 && int(keyFrames_.size()) < opt_.maxKeyFrames) {
    double nearest = 1e9;
    for (const auto& k : keyFrames_) nearest = std::min(nearest, rotationErrorDeg(pose_, k.pose));
    if (nearest >= opt_.keyFrameSpacingDeg) keyFrames_.push_back(sampleCylinderTemplate(pyr, cylinder_, pose_, opt_.templ));
  }
  if (verified) {
    verifiedPose_ = pose_;
    verifiedTemplate_ = current_;
  }
  return out;
}

const CylinderTemplate& CylinderHeadTracker::nearestKeyFrame(const HeadPose& pose, double& angleDeg) const {
  const CylinderTemplate* key = &keyFrames_.front();
  angleDeg = 1e9;
  for (const auto& k : keyFrames_) {
    const double a = rotationErrorDeg(pose, k.pose);
    if (a < angleDeg) angleDeg = a, key = &k;
  }
  return *key;
}

RegistrationResult CylinderHeadTracker::registerOnFineLevels(const CylinderTemplate& templ, const TrackingPyramid& pyr,
                                                             const HeadPose& from) const {
  RegistrationOptions ro = opt_.registration;
  ro.coarsestLevel = 1;
  return registerTemplate(templ, pyr, from, ro);
}

bool CylinderHeadTracker::keyFrameTakesOver(const RegistrationResult& keyMatch, double quality) const {
  return keyMatch.visibleFraction >= opt_.minVisible &&
         keyMatch.quality >= std::max(opt_.keyFrameMinQuality, quality - opt_.keyFrameMaxQualityDrop);
}

TrackResult CylinderHeadTracker::loseToVerified(TrackResult& out) {
  lost_ = true;
  pose_ = verifiedPose_;
  current_ = lastGood_ = verifiedTemplate_;
  out.pose = pose_;
  out.status = TrackStatus::Lost;
  return out;
}

TrackResult CylinderHeadTracker::tryRecover(const cv::Mat& frame, const cv::Mat& grey) {
  // Seeds: the last good pose, and when a re-detector finds the face, its box's position
  // with the last good rotation and with the frontal one.
  std::vector<HeadPose> seeds{pose_};
  cv::Rect searchBox = projectedFaceRect(cylinder_, pose_, camera_, 3 * opt_.searchMarginPx);
  if (redetect_) {
    if (const auto box = redetect_(frame)) {
      const CylinderFit fit = fitCylinderToFaceBox(*box, camera_, opt_.faceWidthMm, opt_.verticalCurvature, opt_.boxWidthShare);
      HeadPose a = fit.pose;
      HeadPose b = a;
      b.rotation = pose_.rotation;
      seeds.push_back(b);
      seeds.push_back(a);
      searchBox = cv::Rect(0, 0, camera_.width, camera_.height);
      if (checking()) {
        // The face's own points say how it is turned: with that rotation the key frames can
        // be matched at any pose, not only near the last good or the frontal one.
        FaceCandidate around;
        around.box = cv::Rect2f(*box);
        if (const auto m = check_.measurePose(frame, around).pose) seeds.push_back(rebasedPose(checkState_, *m, a));
      }
    }
  }
  const TrackingPyramid pyr = buildTrackingPyramid(grey, camera_, opt_.pyramidLevels, searchBox, highPassPx());
  RegistrationResult best;
  for (const HeadPose& s : seeds) {
    for (const CylinderTemplate* t : {&keyFrames_.front(), &lastGood_}) {
      const RegistrationResult r = registerTemplate(*t, pyr, s, opt_.registration);
      // Far from the last good pose only the clean key frame may vouch for the face
      // (ChmOptions::recoverFromTemplateMaxJumpDeg).
      if (t == &lastGood_ && opt_.recoverFromTemplateMaxJumpDeg > 0 &&
          rotationErrorDeg(r.pose, pose_) > opt_.recoverFromTemplateMaxJumpDeg)
        continue;
      if (r.visibleFraction >= opt_.minVisible && r.quality > best.quality) best = r;
    }
  }
  TrackResult out;
  ++lostFrames_;
  if (rotationErrorDeg(best.pose, pose_) > opt_.recoverMaxJumpDeg + opt_.maxTurnPerFrameDeg * lostFrames_) best.quality = 0;
  out.quality = best.quality;
  if (best.quality >= opt_.recoverAbove && opt_.reregister && opt_.reregisterRecovery) {
    // Before the check, so the check judges the pose that is reported.
    // Repeated while it still moves the pose: a recovery far off comes back a few degrees per
    // pass (the fine levels' reach), and one pass left a test face's recovery 14° off.
    for (int pass = 0; pass < std::max(1, opt_.recoveryReregistrationPasses); ++pass) {
      double keyAngle = 0;
      const CylinderTemplate& key = nearestKeyFrame(best.pose, keyAngle);
      if (!(keyAngle < opt_.keyFrameMaxAngleDeg)) break;
      const RegistrationResult kr = registerOnFineLevels(key, pyr, best.pose);
      out.keyFrameQuality = kr.quality;
      out.keyFrameAngle = keyAngle;
      if (!keyFrameTakesOver(kr, best.quality)) break;
      const double moved = rotationErrorDeg(kr.pose, best.pose);
      best.pose = kr.pose;
      out.reregistered = true;
      if (moved < 0.5) break;
    }
  }
  if (best.quality >= opt_.recoverAbove && checking()) {
    // A template can match a wrong pose well (a face-like hand, a turned face): recover
    // only to a pose the face's own points confirm.
    const LandmarkVerdict v = checkLandmarks(check_, checkState_, best.pose, camera_, frame);
    out.landmarkDisagreement = v.disagreementDeg;
    out.landmarkAngle = v.measuredAngleDeg;
    if (v.checked && (!v.faceFound || v.wrong(check_, /*recovery=*/true))) best.quality = 0;
  }
  if (best.quality < opt_.recoverAbove) {
    out.pose = pose_;
    out.status = TrackStatus::Lost;
    return out;
  }
  lost_ = false;
  lostFrames_ = 0;
  noFaceChecks_ = 0;
  pose_ = best.pose;
  adoptTemplate(pyr, pose_);
  verifiedPose_ = pose_;
  verifiedTemplate_ = current_;
  sinceCheck_ = 0;
  out.pose = pose_;
  out.status = TrackStatus::Recovered;
  return out;
}

}  // namespace fc
