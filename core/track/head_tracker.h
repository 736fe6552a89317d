#pragma once
// The head tracker interface (paper §2, issue 5). Two implementations share it so any
// comparison runs both in one process:
//   - "chm": the cylindrical head model tracker (cylinder_head_tracker.h), the paper's method;
//   - "features": the feature-based baseline (feature_head_tracker.h) of the paper's Fig. 8.
// Poses follow core/pose/head_pose.h exactly: head → camera, OpenCV camera frame, mm. The
// head frame is the camera frame at the first frame translated to the tracked head centre
// (the cylinder's centre), so the rotation is the head's rotation relative to the first frame.

#include "core/detect/face_detector.h"
#include "core/pose/head_pose.h"
#include "core/track/cylinder_model.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fc {

enum class TrackStatus { Tracked, Lost, Recovered };
const char* toString(TrackStatus s);  // "tracked" | "lost" | "recovered" (the poses.csv words)

struct TrackResult {
  HeadPose pose;          // last good pose when status == Lost
  TrackStatus status = TrackStatus::Lost;
  double quality = 0;     // 0..1: robust inlier fraction (CHM) or PnP inlier ratio (features)
  bool occluded = false;  // CHM: frame judged occluded, template rolled back (still tracked)
  bool reregistered = false;  // CHM: pose corrected against the reference key frame this frame
  // CHM: how well the nearest key frame matched this frame at its pose (NaN: not tried, the
  // pose was too far from every key frame): a diagnostic for per-frame reports.
  double keyFrameQuality = std::numeric_limits<double>::quiet_NaN();
  double keyFrameAngle = std::numeric_limits<double>::quiet_NaN();  // CHM: degrees to that key frame
  // CHM: degrees from the last pose a clean, landmark-checked frame confirmed (NaN: no check).
  double fromVerifiedDeg = std::numeric_limits<double>::quiet_NaN();
  // CHM with a LandmarkCheck: the check's rotation disagreement on this frame and the measured
  // rotation's angle from the first frame, degrees (NaN: not checked).
  double landmarkDisagreement = std::numeric_limits<double>::quiet_NaN();
  double landmarkAngle = std::numeric_limits<double>::quiet_NaN();
};

// "It knows when it is wrong" (issue 16): an independent per-frame measurement of the head's
// rotation from the face's own points (the landmark network + PnP in practice:
// landmark_check.h) against the tracker's. A pose that no longer explains the image — a
// wrong lock after an occluder, a divergence at large yaw — shows as rotations that
// disagree; the tracker then says `lost` instead of reporting a wrong pose as tracked, and
// recovers only to a pose the measurement confirms.
struct LandmarkMeasurement {
  bool faceFound = false;         // a face was seen where the tracker expects it
  std::optional<HeadPose> pose;   // head → camera pose its points give (none: not measurable)
};
struct LandmarkCheck {
  // Looks for the face in `frame` near `expected` (the first frame's face moved with the
  // tracker's pose) and measures its pose from its own points. Only the rotation relative to
  // the first frame's measurement is used.
  std::function<LandmarkMeasurement(const cv::Mat& frame, const FaceCandidate& expected)> measurePose;
  FaceCandidate start;                 // the first frame's face
  int everyFrames = 5;                 // cadence while tracking; frames judged occluded and recoveries always
  // Also checked: frames that match less well than this (a hand sliding in before the
  // rollback threshold), and frames whose rotation moved this far from the last checked one.
  double checkBelowQuality = 0.9;
  double checkAfterTurnDeg = 8;
  // The pose is judged wrong when the rotations disagree by more than maxDisagreementDeg +
  // disagreementPerMeasuredDeg × the smaller of the two turns (each from the first frame):
  // the landmark pose is accurate near frontal (1.5° mean under 10° on the training faces)
  // and less so the more the face is turned (13° at 40–50°), so the margin grows with the
  // turn; the smaller turn, because a tracker that turned the wrong way while the face came
  // back to frontal, or a measurement under a hand, must not earn itself a wide margin.
  // Chosen on the population's training faces (docs/head-pose.md): 0.7 % false alarms on
  // frames within 5° of the truth, every frame under a ≥ 70 % occluder caught.
  double maxDisagreementDeg = 14;
  double disagreementPerTurnDeg = 1.0;
  // No face where the pose puts it, on this many checks in a row, while the pose is turned
  // less than noFaceTurnDeg from the first frame (where the detector finds a visible face):
  // the pose is not on a face, lost (a frame judged occluded: at once). A template can follow
  // a skin-coloured hand that slides over the face with good match quality (training faces'
  // occluder70: 5 of 16 slid 10–25° with the hand, reported tracked for 30+ frames).
  int noFaceChecks = 2;
  double noFaceTurnDeg = 40;
  // A recovery (a pose found again after a loss) must agree closer: its margin grows by this
  // per degree of turn instead (0: the flat maxDisagreementDeg). Under a hand the measurement
  // itself reads a turn, and the full margin let a recovery land 47° off with 24° of
  // disagreement and then follow the hand as a turned face. Chosen on the training faces'
  // soak (occluder70 + yaw60 with black frames and light jumps, 9 600 frames, shading field
  // on): 1.0 → 51 frames tracked > 10° wrong in the first 3 900 frames, 0 → none in all 9 600,
  // for ≈ 2 % more frames reported lost (docs/population.md, "Recoveries").
  double recoveryPerTurnDeg = 0;
  // The same on a suspect frame (one that matched below checkBelowQuality or that the key
  // frame doubts, ChmOptions::keyFrameDoubtBelow: a hand may be sliding over it, and its
  // measured turn must not widen the margin either); < 0: disagreementPerTurnDeg, as any frame.
  // Off: tried at 0 on the training faces (session 11, docs/population.md): the soak's
  // occluder70 frames tracked > 10° wrong on training faces 12 → 12 in 20 100 frames (moved
  // between cases of the same face), and frames reported lost under the small occluder (face
  // mostly visible) 0 → 32 (raster) and 15 → 50 (VTK).
  double suspectPerTurnDeg = -1;
  bool judgesWrong(double disagreementDeg, double measuredTurnDeg, double trackedTurnDeg, bool recovery = false,
                   bool suspect = false) const {
    const double perTurn = recovery                          ? recoveryPerTurnDeg
                           : suspect && suspectPerTurnDeg >= 0 ? suspectPerTurnDeg
                                                               : disagreementPerTurnDeg;
    return disagreementDeg > maxDisagreementDeg + perTurn * std::min(measuredTurnDeg, trackedTurnDeg);
  }
};

// Called on lost frames to find the face again (e.g. the core/detect detector). Returns a
// face box in pixels, or nothing when no face is seen.
using FaceRedetector = std::function<std::optional<cv::Rect>(const cv::Mat& frame)>;

class HeadTracker {
 public:
  virtual ~HeadTracker() = default;
  // Fits the head model to faceBox in the first frame; the pose there is frontal (R = I).
  // Returns that first frame's result (status tracked), so a pose list can start at frame 0.
  // The box is turned into the cylinder by fitCylinderToFaceBox with the tracker's own
  // options (its boxWidthShare and faceWidthMm).
  virtual TrackResult initialise(const cv::Mat& frame, const cv::Rect& faceBox) = 0;
  // The same from a given starting cylinder and frontal pose, e.g. initialCylinder() of the
  // detector's FaceCandidate (core/track/initial_cylinder.h), which places it from the
  // face's keypoints when the detector has them, so every detector gives the same start.
  virtual TrackResult initialise(const cv::Mat& frame, const CylinderFit& start) = 0;
  // Estimates the pose in the next frame (BGR or grey, same size as the first frame).
  virtual TrackResult track(const cv::Mat& frame) = 0;
  // The same when the caller already has the frame's grey image (the cloning pipeline makes
  // one per frame for its own warp); `frame` stays the original for a colour re-detector.
  virtual TrackResult track(const cv::Mat& frame, const cv::Mat& grey) {
    (void)grey;
    return track(frame);
  }
  virtual void setRedetector(FaceRedetector redetect) = 0;
  // Before initialise(): check the pose against measured feature points (trackers without
  // the ability ignore it).
  virtual void setLandmarkCheck(LandmarkCheck check) { (void)check; }
  // The head geometry the pose refers to (the cloning pipeline warps faces with it).
  virtual const CylinderModel& cylinder() const = 0;
  virtual const PinholeCamera& camera() const = 0;
  virtual std::string name() const = 0;
};

// "chm" or "features"; throws std::invalid_argument for anything else.
std::unique_ptr<HeadTracker> makeHeadTracker(const std::string& method, const PinholeCamera& camera);

}  // namespace fc
