#pragma once
// Ground-truth measurement of the cloning (issue 6, "measured, not assumed"): the avatar is
// rendered (any SyntheticRenderer; fc_render in practice) with known expressions made by
// displacing its feature vertices and deforming with its rig, under scripted head motion;
// the pipeline's δv is compared with the true displacement of the same vertices in the head
// frame, both in inter-ocular distances. Reported as % of IOD (x and y: the image-plane part,
// which is what one camera measures; δv's z comes from the face prior, not from the image).

#include "core/clone/face_analyser.h"
#include "core/clone/known_expressions.h"
#include "core/synth/synthetic_renderer.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace fc {

struct EvaluationCase {
  std::string name;
  MotionScript motion;
  std::vector<ExpressionSegment> expressions;  // empty = pure head motion (cross-talk case)
  // false: the expressions are knownExpressions moved by the rig's RBF (the rig measured
  // against itself). true: they are core/synth ExpressionField names (jaw_open, smile, …)
  // deforming the face independently of the rig (issue 17); the truth is the field's motion
  // of the rig's feature vertices. Needs a 468-vertex FaceMesh face.
  bool expressionField = false;
};

// "expressions" (still frontal head; smile, mouth open, brow raise, blink in turn),
// "expressions_head_motion" (the same under yaw ±20°, pitch ±10°, roll ±8°),
// "rotation_yaw30" (pure yaw 0 → +30° → −30° → 0), "rotation_pitch_roll" (pitch ±20°, roll ±20°).
std::vector<EvaluationCase> standardEvaluationCases();

// The expression field's cases (issue 17): "field_expressions" (still frontal head; jaw_open,
// smile, brow_raise, brow_down, pucker, blink in turn, then jaw_open 0.6 + smile + brow_raise
// together) and "field_expressions_head_motion" (the same under yaw ±25°, pitch ±12° and
// 15 mm of translation). Render them with a face that carries a MouthCavity (core/synth) so
// the parted lips show a dark mouth; evaluateCloning moves the cavity with the lips.
std::vector<EvaluationCase> fieldEvaluationCases();

struct EvaluationOptions {
  bool poseFromTruth = true;        // false: the head tracker below estimates the pose
  std::string tracker = "chm";
  // With the tracker: start it from the default face detector on the first rendered frame
  // (its box and keypoints, through initialCylinder), as `facecloner clone` does; off, from
  // the face's silhouette box at the silhouette share. The feature points start from the truth
  // either way (the feature stage is measured apart from core/detect).
  bool startFromDetector = true;
  bool smoothing = false;           // measure the raw parameters unless asked
  double sensorNoiseGrey = 0;       // Gaussian noise (σ, grey levels) added to every frame, as a camera would
  AnalyserOptions analyser;
  // The face-depth prior of the stabilised frame; null: defaultFaceShapePrior(), as the
  // product. (Experiments: the rendered face's own mesh, to measure what a perfect prior buys.)
  std::shared_ptr<const FaceShapePrior> prior;
  // Called for every measured frame with its index, the measured δv and the case's active
  // expressions ("smile", "jaw_open+smile", "" when none), for measurements made on δv
  // downstream (core/export's ARKit weights).
  std::function<void(int frame, const FeatureTable& dv, const std::string& active)> onMeasuredFrame;
  // Called after every analysed frame with the analyser, for measurements of the stabilised
  // frame itself (its surface, its pixels).
  std::function<void(int frame, const FaceAnalyser& analyser, const Analysis& analysis)> onAnalysedFrame;
};

// One measured frame of a tracker run, the tracker's pose against the truth as what matters
// to the stabilised frame: the relative motion since the neutral frame (the two poses have
// different origins, the CHM's cylinder centre and the head origin, so raw translations are
// not comparable), applied to the true neutral face points.
struct FramePoseDiagnostics {
  int index = 0;
  EulerDeg rotationError;              // of R_est,rel · R_true,relᵀ (camera axes)
  Eigen::Vector3d faceShiftMm = Eigen::Vector3d::Zero();  // mean over the feature points of where
                                       // the tracker's motion puts them minus where they are (camera frame)
  double reprojectionPct = 0;          // mean image distance of those points, % of the neutral IOD in pixels
  double crossTalkPct = 0;             // mean |δv_xy| of this frame's unmoved points
};

struct EvaluationResult {
  std::string caseName, poseSource;
  int frames = 0, measuredFrames = 0, lostFrames = 0;
  // Over every measured frame and feature point, |δv_xy − truth_xy| in % of IOD.
  double meanErrorPct = 0, p95ErrorPct = 0, maxErrorPct = 0;
  // The same restricted to the points an expression moves (truth > 1 % IOD).
  double meanErrorMovingPct = 0;
  // |δv_xy| over points the truth does not move (< 0.5 % IOD): expression cross-talk.
  double meanCrossTalkPct = 0, p95CrossTalkPct = 0, maxCrossTalkPct = 0;
  std::vector<double> meanErrorPerFeaturePct;  // per extendedFeaturePoints() entry (0 if not in the rig)
  double maxRotationDeg = 0;        // largest true head rotation in the case
  double meanPoseErrorDeg = 0;      // tracker vs truth (0 with poseFromTruth)
  std::vector<FramePoseDiagnostics> perFrame;  // measured frames, with a tracker only
  double trackerScale = 1;          // the tracker's depth of the face front / the true one
  // Gain: the slope of δv_xy on truth_xy (least squares through 0) over the points an
  // expression moves (truth > 1 % IOD); per expression kind over the frames where it alone
  // is active (a combination is named "a+b"), in the order met, and over every frame.
  std::vector<std::pair<std::string, double>> gainPerExpression;
  double gain = 0;
  // The same slope per extendedFeaturePoints() entry over every frame that moves it (0 if none).
  std::vector<double> gainPerFeature;
  // Per expression kind (as gainPerExpression), the slope per extendedFeaturePoints() entry
  // (0 where the kind does not move that point): which points under-read an expression.
  std::vector<std::pair<std::string, std::vector<double>>> gainPerExpressionFeature;
};

// Renders the case frame by frame and runs the analysis stage on it (single thread, so the
// numbers do not depend on scheduling). Frames before the calibration ends are not measured.
EvaluationResult evaluateCloning(SyntheticRenderer& renderer, const Rig& rig, const EvaluationCase& c,
                                 const EvaluationOptions& options = {});

// The first-frame initialiser from the truth: feature vertices projected at `pose`, the face
// box from the projected rest mesh.
FaceInitialiser truthInitialiser(const SyntheticHead& head, const Rig& rig, const HeadPose& pose,
                                 const PinholeCamera& camera);
// A cylinder for truth poses: axis through the head origin, front surface at the nose tip.
CylinderModel truthCylinder(const SyntheticHead& head);

}  // namespace fc
