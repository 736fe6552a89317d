#pragma once
// The cylindrical head model tracker (paper §2): each frame, the template (the face region
// of the previous frame mapped onto the cylinder) is registered to the new frame by
// Gauss–Newton (template_registration.h). Around it, the robustness the paper and Xiao,
// Kanade & Cohn (2002) describe:
//   - dynamic template: after a good frame the template becomes that frame's face region;
//   - occlusion rollback: when a frame matches badly (an occluder), its region is not taken
//     and the last good template is kept;
//   - outlier exclusion: the pixels IRLS rejected in a frame do not enter the next template,
//     so an occluder sliding in slowly (too little per frame to trigger the rollback) is not
//     absorbed into the template either;
//   - re-registration: near the reference key frame (the first frame's template) the pose
//     is refined against it, so frame-to-frame errors do not accumulate into drift;
//   - loss detection and re-detection: when the match fails, the tracker says so and tries
//     each frame to register the key frame again, seeded by the re-detector's box if any;
//   - with a LandmarkCheck (head_tracker.h, issue 16): a pose the face's own landmarks
//     contradict is reported lost too, and a recovery must agree with them.
// Hand-written: no library implements a cylinder-model tracker.

#include "core/track/cylinder_template.h"
#include "core/track/head_tracker.h"
#include "core/track/landmark_check.h"
#include "core/track/template_registration.h"

namespace fc {

struct ChmOptions {
  int pyramidLevels = 3;
  double faceWidthMm = 150;     // assumed metric face width (sets the scale, see cylinder_model.h)
  double verticalCurvature = 0; // 0: the paper's cylinder; > 0: ellipsoidal (cylinder_model.h)
  // The share of the face box's width the cylinder spans (cylinder_model.h): the detector's
  // box is wider than the part of the face a cylinder fits (docs/head-pose.md, "Why").
  double boxWidthShare = kDetectorBoxCylinderShare;
  TemplateOptions templ;
  RegistrationOptions registration;
  double occludedBelow = 0.80;  // quality under which the frame is judged occluded (rollback)
  double lostBelow = 0.45;      // quality under which tracking is lost
  double minVisible = 0.35;     // visible fraction of the template under which tracking is lost
  // Key-frame match quality needed to recover after a loss: not below occludedBelow, since a
  // recovery on a frame that tracking would judge occluded trusts the occluder's pixels (and
  // the landmark check's measurement under them). At 0.75 a test face under the soak's
  // occluder70 recovered twice at 0.77 / 0.80, 15–17° off, its check 11–14° (within the
  // margin); the training soak's 51 recoveries (14 400 frames) all matched at ≥ 0.84, so 0.80
  // changes nothing there (docs/reliability.md, population soak, session 10).
  double recoverAbove = 0.80;
  bool dynamicTemplate = true;  // false: always register the first frame's template
  bool rollback = true;
  bool excludeOutliers = true;  // keep last frame's outlier pixels out of the new template
  bool reregister = true;
  double keyFrameMaxAngleDeg = 30;  // re-register only this close to the key frame's rotation
  // The key frame's pose is taken when it matches this well, and not much worse than the
  // previous frame's template (which, one frame old, nearly always matches better).
  double keyFrameMinQuality = 0.7;
  double keyFrameMaxQualityDrop = 0.15;
  // More key frames (Xiao et al.): a frame whose pose was just confirmed against a key frame,
  // at least this far in rotation from every key frame, becomes one (0 = only the first).
  // 10°: the frontal key frame alone stops matching (quality < 0.7) well inside its 30°
  // on combined rotations, and the dynamic template then drifted up to 16° on the way
  // (VTK `drift` case, max error 16.1° → 2.1°); at 15° the chain breaks as before.
  double keyFrameSpacingDeg = 10;
  int maxKeyFrames = 16;
  int searchMarginPx = 40;          // level-0 pixels the head may move between frames
  // A recovery may only land this near the last good rotation: recoverMaxJumpDeg plus
  // maxTurnPerFrameDeg per frame the face was lost (issue 16). A head does not turn 60° in
  // two frames, but a template can match a hand turned that far: on the training faces'
  // occluder70 case a recovery under the half-raised hand jumped 67° and then reported
  // `tracked` for 40 frames. 10°/frame is 300°/s at 30 fps, twice the fastest shake measured.
  // Turn the relief to the first frame's face rotation as the landmark pose measures it
  // (bias-corrected below), up to maxReliefTurnDeg. Off by default: measured on the training
  // faces (yaw / pitch, 6 faces, raster) it made the pose worse, 0.89 / 0.79° → 1.59 / 1.51°:
  // the measurement scatters ±3° from face to face, more than the faces' own tilt from the
  // mean. A face that starts tilted from the mean face's frontal (the astronaut is pitched
  // ≈ 6° from it) therefore tracks with a mis-tilted relief (docs/population.md).
  bool orientRelief = false;
  double maxReliefTurnDeg = 30;
  // What the landmark pose reads on a frontal face: the network's points sit a little off the
  // mean model's vertices, and PnP turns that into a rotation. The mean over the 16 training
  // faces rendered frontally (raster, 640×480): yaw −2.0°, pitch 10.4°, roll −0.2°.
  EulerDeg reliefMeasurementBias{-2.0, 10.4, -0.2};
  double recoverMaxJumpDeg = 20;
  double maxTurnPerFrameDeg = 10;
  // Register on a high-passed image (tracking_pyramid.h): σ = this share of the cylinder's
  // projected width. 0 = the paper's intensities. Off: measured on the training faces (raster,
  // 640×480; off / 0.015 / 0.03 / 0.05) it fixes the swinging light (lighting case 3.04 / 1.19 /
  // 1.10 / 2.05°, frames tracked > 10° wrong 69 / 19 / 9 / 0) but breaks yaw ±60° on one face
  // (1.25 / 2.07 / 2.06 / 2.01°, 0 / 98 / 25 / 45 silent frames; voc001009_girl diverges to
  // 15–17°) and loosens the occluder (occluder70 0.55 → 0.81° at 0.03). Half of it (the blur ×
  // 0.6 subtracted) keeps yaw60 (1.03°) and loses the lighting gain (2.85°). docs/population.md.
  double highPassFaceShare = 0;
  // The key frame's doubt (issue 16): a frame the nearest key frame matches worse than this at
  // the tracked pose does not become the template, and it is checked against the landmarks.
  // A skin-coloured hand sliding over the face changes it a little each frame, so the dynamic
  // template adopts it frame by frame and keeps matching well (0.89–1.0) while it follows the
  // hand away from the head; the key frames were taken before the hand came, and they stop
  // matching (0.46 at 41 % hidden on training face bald_a_2, which then tracked 13° wrong for
  // 19 frames). 0 = off. Chosen on the training faces (lighting, occluder, occluder70, both
  // renderers, 640×480; 0.55 / 0.65 / 0.75 / 0.80 / 0.85): occluder70 frames tracked > 10°
  // wrong 2 + 27 → 1 + 0 / 0 / 0 / 0 / 2 + 1, and the swinging light, whose key frames match
  // 0.58–0.75 on its strongest frames, tracked better with its template held (1.10 / 1.44° →
  // 0.94 / 1.28° at 0.80). The key frames match ≥ 0.87 on every frame of every other case.
  // 0.80 = occludedBelow: the key frame is held to the template's own standard. Only within
  // keyFrameSpacingDeg of the key frame (cylinder_head_tracker.cpp says why).
  // OFF by default (0): the key frames are neutral faces, and an expression is not one. On the
  // astronaut's rig-made expressions (`facecloner bench --accuracy`) 0.80 doubted a fifth of the
  // frames: pose error 0.66 → 1.13°, δv error 0.65 → 1.09 % IOD, and a landmark check on each
  // (pipeline 163 → 140 fps per core). On the population's expression field it changed nothing
  // (docs/population.md, "Session 11"). `evaluate-pose --key-frame-doubt 0.8` runs it.
  double keyFrameDoubtBelow = 0;
  // The face the key frame does not recognise (issue 16, session 12): a frame the nearest key
  // frame within keyFrameMaxAngleDeg matches below this at the tracked pose cannot confirm a
  // pose for the landmark check; a check that finds no face under it loses it, as for a frame
  // judged occluded; and the check judges it with the recoveries' flat margin (the turn does
  // not widen it). Why: a hand that slides in slowly is adopted by the dynamic template frame by
  // frame, so the template keeps matching (0.93–0.97) while the pose slides with the hand, and
  // a frame half under the hand could confirm the template that holds it; the key frames, taken
  // before the hand came, stop matching (0.41–0.55 on the training faces' wrong frames). Unlike
  // keyFrameDoubtBelow the template is still adopted: an expression keeps its own. Chosen on the
  // training faces (docs/population.md, "Session 12"): the key frames match ≥ 0.87 on every
  // frame of the head motions and ≥ 0.56 under the swinging light (whose frames then only stop
  // confirming: lighting figures unchanged at 0.6 and 0.7). 0.6 → 0.7 for the soak's training
  // face voc007676_blonde, where the key frame fell 0.91 → 0.62 as the hand came and a check 19°
  // off (inside the turn-widened margin) confirmed a pose 12.7° wrong: 5 → 0 wrong frames.
  // The astronaut's rig-made expressions (`bench --accuracy`) and the population's expression
  // field read the same to every digit at 0.6 and 0.7. 0 = off.
  double unrecognisedBelow = 0.7;
  // A recovery further than this from the last good rotation must be matched by the first key
  // frame, not by the last good template: that template was sampled while the face was still
  // tracked, and a hand that was sliding in is in it. On the training faces (VTK occluder70,
  // bald_a_1) the landmark pose measured under the hand seeded a recovery 62° off that the
  // last good template, hand and all, matched at 0.86 (and the check, measuring the same
  // frame, agreed with its own seed); it then tracked the hand for 27 frames. 0 = off.
  double recoverFromTemplateMaxJumpDeg = 20;
  // A recovered pose is re-registered against its nearest key frame on the fine levels, as every
  // tracked frame is (reregister): the recovery's own registration starts from a seed, often
  // the landmark pose, and may stop short. A test face's recovery as a hand left (VTK
  // voc001009_woman, occluder70) matched at 0.94 but 10.1° off; the next frame's key-frame
  // re-registration took it to 0.5°. No new threshold: the key frame's pose is taken on the
  // same terms as in tracking (keyFrameMinQuality, keyFrameMaxQualityDrop).
  bool reregisterRecovery = true;
  // At most this many passes, each while the last still turned the pose by ≥ 0.5°: a recovery far
  // off comes back a few degrees a pass (the fine levels' reach). One pass left a test face's
  // recovery 14.1° off (raster voc001009_woman, 1280×720, occluder: the old code locked there,
  // 35 frames > 10°); 3 passes 0.8°, 6 passes 0.6° (docs/population.md, session 14).
  int recoveryReregistrationPasses = 5;
};

class CylinderHeadTracker : public HeadTracker {
 public:
  explicit CylinderHeadTracker(const PinholeCamera& camera, ChmOptions options = {});

  TrackResult initialise(const cv::Mat& frame, const cv::Rect& faceBox) override;
  TrackResult initialise(const cv::Mat& frame, const CylinderFit& start) override;
  TrackResult track(const cv::Mat& frame) override;
  TrackResult track(const cv::Mat& frame, const cv::Mat& grey) override;
  void setRedetector(FaceRedetector redetect) override { redetect_ = std::move(redetect); }
  void setLandmarkCheck(LandmarkCheck check) override { check_ = std::move(check); }
  const CylinderModel& cylinder() const override { return cylinder_; }
  const PinholeCamera& camera() const override { return camera_; }
  std::string name() const override { return "chm"; }

  const ChmOptions& options() const { return opt_; }
  const HeadPose& referencePose() const { return keyFrames_.front().pose; }
  int keyFrameCount() const { return int(keyFrames_.size()); }
  // How many frames' regions became the template (dynamic updates) and how many times the
  // last good template was restored instead (rollbacks): observable for tests and views.
  int templateUpdates() const { return updates_; }
  int rollbacks() const { return rollbacks_; }

 private:
  TrackResult tryRecover(const cv::Mat& frame, const cv::Mat& grey);
  TrackResult loseToVerified(TrackResult& out);  // lost, back to the last confirmed pose and template
  const CylinderTemplate& nearestKeyFrame(const HeadPose& pose, double& angleDeg) const;
  // A registration from a pose already within a pixel or two: the fine levels only.
  RegistrationResult registerOnFineLevels(const CylinderTemplate& templ, const TrackingPyramid& pyr, const HeadPose& from) const;
  // The key-frame re-registration's terms (reregister): the key frame's pose is taken when it
  // matches well and not much worse than `quality`.
  bool keyFrameTakesOver(const RegistrationResult& keyMatch, double quality) const;
  bool checking() const { return check_.measurePose && checkState_.active(); }
  double highPassPx() const;  // the pyramid's high-pass σ at the current pose (level-0 pixels)
  void adoptTemplate(const TrackingPyramid& pyr, const HeadPose& pose,
                     const std::vector<cv::Point2f>& outliers = {});

  PinholeCamera camera_;
  ChmOptions opt_;
  CylinderModel cylinder_;
  std::vector<CylinderTemplate> keyFrames_;  // [0] = the reference (first frame)
  CylinderTemplate current_;   // the template the next frame is registered to
  CylinderTemplate lastGood_;  // restored on occlusion
  HeadPose pose_;              // last estimate (last good one while lost)
  bool lost_ = true;
  bool initialised_ = false;
  int updates_ = 0, rollbacks_ = 0;
  FaceRedetector redetect_;
  LandmarkCheck check_;
  LandmarkCheckState checkState_;
  int sinceCheck_ = 0;
  int lostFrames_ = 0;                          // frames since the face was lost
  int noFaceChecks_ = 0;                        // checks in a row that found no face
  HeadPose verifiedPose_;                       // the last pose the check confirmed
  CylinderTemplate verifiedTemplate_;           // and the template at that time
};

}  // namespace fc
