#pragma once
// Head pose measured on a rendered scripted sequence (issue 16's population evaluation): any
// SyntheticRenderer draws the face under a MotionScript; the tracker starts as `facecloner
// track` does (the default face detector on frame 0, its feature points, initialCylinder; the
// detector re-detects after a loss), and every frame's pose is compared with the truth.
// Frames are rendered one at a time, so a 1000-frame case needs no more memory than one.

#include "core/synth/scripted_scene.h"
#include "core/track/pose_accuracy.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace fc {

struct PoseRunOptions {
  std::string method = "chm";   // "chm" | "features"
  double faceWidthMm = 150;     // the tracker's assumed face width (its metric scale)
  double sensorNoiseGrey = 0;   // Gaussian noise σ (grey levels) added to each frame, as a camera would
  double silentErrorDeg = 10;   // a frame reported tracked with more error than this is a silent failure
  double heavyOcclusion = 0.7;  // occluded fraction at which the tracker should say `lost`
  bool faceRelief = true;       // the cylinder carries the mean face's relief (face_relief.h)
  bool landmarkCheck = true;    // the tracker checks its pose against the landmark network (landmark_check.h)
  double maxDisagreementDeg = -1;  // > 0: overrides LandmarkCheck::maxDisagreementDeg
  double disagreementPerTurnDeg = -1;  // ≥ 0: overrides LandmarkCheck::disagreementPerTurnDeg
  int checkEveryFrames = 0;     // > 0: overrides LandmarkCheck::everyFrames
  double recoveryPerTurnDeg = -1;  // ≥ 0: overrides LandmarkCheck::recoveryPerTurnDeg
  double suspectPerTurnDeg = -2;   // ≥ -1: overrides LandmarkCheck::suspectPerTurnDeg
  int shadingBasis = -1;        // ≥ 0: overrides the registration's ShadingFieldOptions::basis
  double highPassFaceShare = -1;  // ≥ 0: overrides ChmOptions::highPassFaceShare
  double keyFrameDoubtBelow = -1;  // ≥ 0: overrides ChmOptions::keyFrameDoubtBelow (0 = off)
  double unrecognisedBelow = -1;   // ≥ 0: overrides ChmOptions::unrecognisedBelow (0 = off)
  double recoverFromTemplateMaxJumpDeg = -1;  // ≥ 0: overrides ChmOptions::recoverFromTemplateMaxJumpDeg
  bool reregisterRecovery = true;  // ChmOptions::reregisterRecovery
  int recoveryReregistrationPasses = -1;  // ≥ 1: overrides ChmOptions::recoveryReregistrationPasses
  // Also measure the landmark pose alone on every frame (as the check does, around the
  // tracker's pose) and record its own error: to judge the check's measurement itself.
  bool landmarkPoseError = false;
  // Called on each rendered frame before it is tracked (the population soak's lighting jumps
  // and black frames); the truth is unchanged, so a frame it ruins and the tracker still
  // reports tracked with a wrong pose counts as a silent failure.
  std::function<void(int frame, cv::Mat& bgr)> perturb;
};

struct PoseRunResult {
  PoseErrorStats stats;             // as `facecloner track --truth` prints (lost frames excluded)
  double p95Rotation = 0;           // over frames reported tracked/recovered, degrees
  int framesToRecover = -2;         // after the occluder (pose_accuracy.h); -1 never, -2 no occluder
  int silentFailures = 0;           // frames reported tracked/recovered with error > silentErrorDeg
  int heavyOccludedFrames = 0;      // frames with occluded fraction ≥ heavyOcclusion ...
  int heavyOccludedLost = 0;        // ... of which the tracker reported lost
  bool detectorFoundFace = false;   // false: the start was the face's silhouette box
  double trackMsPerFrame = 0;       // wall time of track() alone
  std::vector<double> rotationError;  // per frame, degrees, whatever the status
  std::vector<std::string> status;    // per frame: tracked | lost | recovered
  std::vector<double> disagreement;   // per frame, the landmark check's (NaN: not checked)
  std::vector<double> occludedFraction;  // per frame, the share of the face the hand hid
  std::vector<double> quality;           // per frame, the tracker's match quality (TrackResult::quality)
  std::vector<double> keyFrameQuality;   // per frame, TrackResult::keyFrameQuality (NaN: not tried)
  std::vector<double> fromVerifiedDeg;   // per frame, TrackResult::fromVerifiedDeg
  std::vector<char> judgedOccluded;      // per frame, TrackResult::occluded
  std::vector<EulerDeg> estimated, truth;  // per frame, relative to frame 0
  std::vector<double> landmarkPoseError;   // with options.landmarkPoseError: per frame, degrees (NaN: none)
  std::vector<double> landmarkPoseAngle;   // ... and the measured rotation's angle from the first frame
};

// Renders `scene`'s frames and tracks them. Throws std::invalid_argument for an unknown method.
PoseRunResult runRenderedPoseCase(const ScriptedScene& scene, const PoseRunOptions& options);

}  // namespace fc
