#pragma once
// The analysis phase of one frame (paper: the first of the "two parallel phases"): head pose
// (core/track), feature points in the pose-stabilised frame (LK), animation parameters δv
// (eq. 13–16) with neutral calibration and One-Euro smoothing, and what to do when the face
// is lost: say so and ease δv back to neutral rather than freeze or snap.
// One analyser per video stream; not thread-safe (the pipeline runs it on one thread).

#include "core/clone/animation_parameters.h"
#include "core/clone/eyelid_profile.h"
#include "core/clone/face_shape_prior.h"
#include "core/clone/feature_tracker.h"
#include "core/clone/frame_source.h"
#include "core/clone/landmark_fusion.h"
#include "core/clone/one_euro_filter.h"
#include "core/clone/stabilised_face.h"
#include "core/clone/stabilised_landmarks.h"
#include "core/detect/face_detector.h"
#include "core/track/head_tracker.h"

#include <functional>
#include <memory>
#include <optional>

namespace fc {

// The face found in a first frame: its box (the detector's convention) and the feature points
// (extendedFeaturePoints() order, 12 or 16 of them; NaN = absent). With `candidate` (the
// detector's face, keypoints included) the head tracker starts from core/track's
// initialCylinder, which places the cylinder from the feature points (else the detector's
// keypoints), so its start does not depend on the detector's framing habits; without, from
// the box.
struct FaceInit {
  cv::Rect box;
  std::vector<cv::Point2f> points;
  std::optional<FaceCandidate> candidate;
  // The points the start cylinder is placed from when not `points` (same order): e.g. the
  // landmark network's, where `points` are known ones (ground-truth runs start the tracker as
  // the product does, from the detector's points, and the feature stage from the truth).
  std::vector<cv::Point2f> cylinderPoints;
};
using FaceInitialiser = std::function<std::optional<FaceInit>(const cv::Mat& bgr)>;
using TrackerFactory = std::function<std::unique_ptr<HeadTracker>(const PinholeCamera&)>;

// core/detect: the default detector's best face, then initFeaturePoints. Throws DetectError
// when the detector's model files are missing.
FaceInitialiser detectorInitialiser();
// The same detector's best face box only: what the head tracker needs to find a lost face
// again, every frame until it is found, so without the feature points' landmark network
// (≈ half of detectorInitialiser's time).
FaceRedetector detectorRedetector();
// core/track's makeHeadTracker(method) ("chm" or "features").
TrackerFactory namedTracker(const std::string& method);

enum class CloneStatus { Searching, Calibrating, Tracking, Lost };
const char* toString(CloneStatus s);  // "searching" | "calibrating" | "tracking" | "lost"

struct AnalyserOptions {
  StabilisedFaceOptions stabilised;
  FeatureTrackOptions lk;
  int calibrationFrames = 10;   // neutral calibration length (the user's rest face)
  double lostEaseSec = 0.4;     // while lost, δv decays to neutral with this time constant
  // The head tracker's pose error (≈ 1–3° for the CHM) shifts every stabilised point alike;
  // the four eye corners are the face's most rigid feature points (no expression of ours
  // moves them), so their mean δv is taken as that residual rigid motion and subtracted
  // from every point. Off: δv is exactly eq. 16 on the tracker's pose.
  bool removeResidualMotion = true;
  // Warp with the face prior's motion equivalent to the tracker's (StabilisedFace::facePose,
  // model_motion_transfer.h) rather than the tracker's pose of its cylinder as it is. Not for
  // true poses, which are the face's own motion already.
  bool transferTrackerMotion = true;
  // Face-prior pixels hidden at the current pose (behind the nose) show the neutral template
  // instead of whatever covers them (StabilisedFace::warp's fill). Off by default: measured,
  // it helps a little on fc_render frames (yaw ±30° cross-talk 1.87 → 1.74 % IOD) and hurts on
  // core/track's drawn face (face_analyser_test's turn: 2.4 % instead of < 2 %).
  bool occlusionFill = false;
  // Ground-truth runs only: take the pose from SourceFrame::truePose instead of the tracker,
  // with this cylinder (so the feature stage is measured apart from the pose stage).
  bool poseFromTruth = false;
  CylinderModel truthCylinder;
  // Finds a lost face again (e.g. detectorRedetector()); unset: the initialiser's box.
  FaceRedetector redetector;
  // The head tracker checks its pose against the face's own landmarks (LandmarkCheck,
  // core/track/landmark_check.h): a wrong pose turns the status lost instead of driving the
  // avatar. Needs the detector's FaceCandidate from the initialiser.
  bool landmarkCheck = true;
  // The head tracker's cylinder carries the mean face's relief (core/track/face_relief.h),
  // as `facecloner track` does; the stabilised pixels off the face prior stay on the bare
  // cylinder, and the motion transfer pairs the prior with the relief the pose moves
  // (StabilisedFace's trackerModel). Measured on the training faces' moving-head expressions
  // (with the fitted prior): pose error 3.2 → 1.5°, false δv 1.47 → 0.84 % IOD.
  bool faceRelief = true;
  // The face prior (the constructor's, e.g. the built-in face) replaced by the population's
  // shape model fitted to this face's neutral feature points (face_shape_model.h): its depth
  // is the stabilised frame's. Needs resources/clone/face_shape_model.yml; without it, or
  // without a prior, the constructor's prior as it is.
  bool fitShapePrior = true;
  double shapeFitNoiseIod = 0.02;  // fitFaceShape's point noise (chosen on the training faces)
  // The landmark network's reading of every stabilised frame, fused with LK (issue 17:
  // landmark_fusion.h, stabilised_landmarks.h). Needs the network's model file; without it
  // LK alone, as with enabled = false.
  LandmarkFusionOptions fusion;
  // The eyelid points read from the eye's dark band instead of LK (eyelid_profile.h).
  EyelidOptions eyelids;
};

struct Analysis {
  CloneStatus status = CloneStatus::Searching;
  TrackStatus trackStatus = TrackStatus::Lost;
  double quality = 0;
  HeadPose pose, neutralPose;
  HeadPose facePose;                        // the pose the frame was stabilised with (see transferTrackerMotion)
  double faceIodMm = 0;
  FeatureTable dv = zeroFeatureTable();     // calibrated (and smoothed if on), head frame, IODs
  FeatureTable dvRaw = zeroFeatureTable();  // eq. 16 before calibration and smoothing
  std::vector<float> confidence;            // per extended feature
  std::vector<cv::Point2f> imagePoints;     // tracked features in this frame's image (NaN = absent)
  double poseMs = 0, featuresMs = 0, parametersMs = 0;
};

class FaceAnalyser {
 public:
  // prior: the face-depth prior (null: cylinder only).
  FaceAnalyser(TrackerFactory trackers, FaceInitialiser initialiser, AnalyserOptions options = {},
               std::shared_ptr<const FaceShapePrior> prior = nullptr);

  Analysis analyse(const SourceFrame& frame, bool smoothing, const OneEuroSettings& filter);
  void recalibrate();  // the next calibrationFrames frames become the new neutral
  void reset();        // forget the face: the next frame searches again
  const StabilisedFace* stabilisedFace() const { return face_.get(); }
  const cv::Mat& lastStabilised() const { return stab_; }
  const HeadTracker* tracker() const { return tracker_.get(); }

 private:
  bool start(const SourceFrame& frame, Analysis& a);
  double iodStabilisedPx() const;  // outer eye corners at neutral, stabilised pixels (NaN if absent)

  TrackerFactory trackers_;
  FaceInitialiser init_;
  AnalyserOptions opt_;
  std::shared_ptr<const FaceShapePrior> prior_;
  std::shared_ptr<const FaceShapePrior> userPrior_;  // prior_ fitted to the face being tracked (fitShapePrior)
  std::unique_ptr<HeadTracker> tracker_;
  std::unique_ptr<StabilisedFace> face_;
  FeatureTracker features_;
  std::unique_ptr<StabilisedLandmarks> landmarks_;  // null: LK alone; kept across starts (its set-up is slow)
  LandmarkFusion fusion_;
  EyelidProfile eyelids_;
  NeutralCalibration calibration_;
  OneEuroFilterBank filter_;
  std::vector<cv::Point2f> neutralStab_;
  HeadPose neutralPose_;
  double iodMm_ = 0;
  FeatureTable lastDv_ = zeroFeatureTable();
  double lastT_ = 0;
  cv::Mat grey_, stab_, neutralImage_;
};

}  // namespace fc
