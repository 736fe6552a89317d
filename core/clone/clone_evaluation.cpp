#include "core/clone/clone_evaluation.h"

#include "core/detect/feature_point_init.h"

#include "core/clone/synthetic_frame_source.h"
#include "core/features/feature_points.h"
#include "core/synth/expression_field.h"
#include "core/synth/mouth_cavity.h"
#include "core/track/cylinder_head_tracker.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace fc {
namespace {

MotionKey key(double frame, double yaw, double pitch, double roll) {
  MotionKey k;
  k.frame = frame;
  k.yaw = yaw;
  k.pitch = pitch;
  k.roll = roll;
  return k;
}

std::vector<ExpressionSegment> fourExpressions(int start) {
  std::vector<ExpressionSegment> s;
  for (const auto& n : knownExpressionNames()) {
    s.push_back({n, start, 30, 1.0});
    start += 30;
  }
  return s;
}

// Each expression field expression for 30 frames, then three of them together.
std::vector<ExpressionSegment> fieldExpressions(int start) {
  std::vector<ExpressionSegment> s;
  for (const auto& n : ExpressionField::names()) {
    s.push_back({n, start, 30, 1.0});
    start += 30;
  }
  s.push_back({"jaw_open", start, 30, 0.6});
  s.push_back({"smile", start, 30, 1.0});
  s.push_back({"brow_raise", start, 30, 1.0});
  return s;
}

// Σ estimate·truth and Σ truth·truth: the least-squares slope through 0.
struct Slope {
  double num = 0, den = 0;
  double value() const { return den > 0 ? num / den : 0; }
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[size_t(std::min<double>(double(v.size() - 1), std::floor(q * double(v.size() - 1) + 0.5)))];
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / double(v.size());
}

}  // namespace

std::vector<EvaluationCase> standardEvaluationCases() {
  std::vector<EvaluationCase> cs;
  cs.push_back({"expressions", MotionScript("still", {key(0, 0, 0, 0)}, 135), fourExpressions(12)});
  cs.push_back({"expressions_head_motion",
                MotionScript("head_motion",
                             {key(0, 0, 0, 0), key(12, 0, 0, 0), key(40, 20, -10, 5), key(70, -20, 10, -8),
                              key(100, 15, 8, 0), key(134, 0, 0, 0)},
                             135),
                fourExpressions(12)});
  cs.push_back({"rotation_yaw30",
                MotionScript("yaw30", {key(0, 0, 0, 0), key(12, 0, 0, 0), key(40, 30, 0, 0), key(80, -30, 0, 0),
                                       key(100, 0, 0, 0)},
                             101),
                {}});
  cs.push_back({"rotation_pitch_roll",
                MotionScript("pitch_roll", {key(0, 0, 0, 0), key(12, 0, 0, 0), key(35, 0, 20, 0), key(60, 0, -20, 0),
                                            key(80, 0, 0, 20), key(100, 0, 0, -20), key(115, 0, 0, 0)},
                             116),
                {}});
  return cs;
}

std::vector<EvaluationCase> fieldEvaluationCases() {
  const int frames = 12 + 30 * int(ExpressionField::names().size() + 1) + 3;
  std::vector<EvaluationCase> cs;
  cs.push_back({"field_expressions", MotionScript("still", {key(0, 0, 0, 0)}, frames), fieldExpressions(12), true});
  MotionKey a = key(60, 25, -12, 0), b = key(120, -25, 12, 0), d = key(180, 15, 8, 0);
  a.tx = 15;
  b.tx = -15;
  b.ty = 10;
  d.tz = 15;
  cs.push_back({"field_expressions_head_motion",
                MotionScript("head_motion", {key(0, 0, 0, 0), key(12, 0, 0, 0), a, b, d, key(frames - 1, 0, 0, 0)}, frames),
                fieldExpressions(12), true});
  return cs;
}

CylinderModel truthCylinder(const SyntheticHead& head) {
  const Positions h = head.headVertices(nullptr);
  CylinderModel c;
  c.radius = -h.col(2).minCoeff();
  c.halfHeight = 0.5 * head.extentMm().y() + 20;
  return c;
}

FaceInitialiser truthInitialiser(const SyntheticHead& head, const Rig& rig, const HeadPose& pose,
                                 const PinholeCamera& camera) {
  const ImagePoints p = head.projectVertices(nullptr, pose, camera);
  std::vector<cv::Point2f> pts(extendedFeaturePoints().size(), cv::Point2f(NAN, NAN));
  for (const auto& c : rig.correspondences)
    pts[size_t(c.feature)] = cv::Point2f(float(p(c.vertex, 0)), float(p(c.vertex, 1)));
  const Eigen::Vector2d lo = p.colwise().minCoeff(), hi = p.colwise().maxCoeff();
  FaceInit init;
  init.box = cv::Rect(cv::Point(int(lo.x()), int(lo.y())), cv::Point(int(hi.x()), int(hi.y())));
  init.points = pts;
  return [init](const cv::Mat&) { return std::optional<FaceInit>(init); };
}

EvaluationResult evaluateCloning(SyntheticRenderer& renderer, const Rig& rig, const EvaluationCase& c,
                                 const EvaluationOptions& opt) {
  const SyntheticHead& head = renderer.head();
  // A render mesh may carry a mouth cavity after the face's vertices: the face alone is
  // deformed (by the rig or by the expression field) and the cavity placed from its lips.
  const MouthCavity cavity;
  const bool withCavity = cavity.carriedBy(head.vertexCount());
  const Positions rest = withCavity ? Positions(head.restVertices().topRows(kFaceMeshVertexCount)) : head.restVertices();
  std::optional<RbfDeformer> deformer;
  std::optional<ExpressionTimeline> timeline;
  std::optional<ExpressionField> field;
  if (c.expressionField) {
    field.emplace(rest);
  } else {
    deformer.emplace(rest, rigBasis(rig, rest), rig.rbf);
    timeline.emplace(rig, rest, c.expressions);
  }
  auto deformedAt = [&](int i) -> std::optional<Positions> {
    if (c.expressions.empty()) return std::nullopt;
    Positions face;
    if (field) {
      std::vector<ExpressionAmount> amounts;
      for (const auto& s : c.expressions) amounts.push_back({s.name, segmentEnvelope(s, i) * s.strength});
      face = field->deformed(amounts);
    } else {
      face = deformer->deform(rigDisplacements(rig, timeline->at(i)));
    }
    return withCavity ? cavity.appendTo(face) : face;
  };

  SceneOptions scene;
  SyntheticFrameSource source(renderer, c.motion, scene, deformedAt);
  const HeadPose pose0 = source.scene().truePose(0);

  AnalyserOptions ao = opt.analyser;
  ao.poseFromTruth = opt.poseFromTruth;
  ao.truthCylinder = truthCylinder(head);
  // The truth initialiser's box is the face's silhouette, not a detector's: the CHM spans the
  // silhouette share of it (core/track/cylinder_model.h), at the head's true width.
  TrackerFactory trackers = namedTracker(opt.tracker);
  if (opt.tracker == "chm") {
    const double widthMm = head.extentMm().x();
    trackers = [widthMm](const PinholeCamera& cam) -> std::unique_ptr<HeadTracker> {
      ChmOptions o;
      o.boxWidthShare = kSilhouetteBoxCylinderShare;
      o.faceWidthMm = kSilhouetteBoxCylinderShare * widthMm;
      return std::make_unique<CylinderHeadTracker>(cam, o);
    };
  }
  FaceInitialiser init = truthInitialiser(head, rig, pose0, scene.camera);
  if (!opt.poseFromTruth && opt.startFromDetector) {
    trackers = namedTracker(opt.tracker);
    std::shared_ptr<FaceDetector> detector = makeFaceDetector();
    init = [truth = init, detector](const cv::Mat& bgr) -> std::optional<FaceInit> {
      auto i = truth(bgr);
      const auto faces = detector->detect(bgr);
      if (!i || faces.empty()) return std::nullopt;
      i->box = cv::Rect(faces.front().box) & cv::Rect(0, 0, bgr.cols, bgr.rows);
      i->candidate = faces.front();
      // The cylinder from the detector's feature points, as `facecloner clone` places it
      // (the feature stage still starts from the truth).
      i->cylinderPoints = initFeaturePoints(bgr, faces.front()).points;
      return i;
    };
  }
  FaceAnalyser analyser(trackers, init, ao,
                        opt.prior ? opt.prior : std::make_shared<FaceShapePrior>(defaultFaceShapePrior()));

  // Truth in head-frame IODs: the rig's feature vertices, rest vs deformed.
  const Positions restHead = head.headVertices(nullptr);
  int vr = -1, vl = -1;
  for (const auto& cr : rig.correspondences) {
    if (cr.feature == kRightEyeOuter) vr = cr.vertex;
    if (cr.feature == kLeftEyeOuter) vl = cr.vertex;
  }
  const double iod = (restHead.row(vr) - restHead.row(vl)).norm();
  // The feature points at the neutral frame in the camera frame, for the pose diagnostics.
  std::vector<Eigen::Vector3d> neutralCam;
  for (const auto& cr : rig.correspondences) neutralCam.push_back(pose0.apply(restHead.row(cr.vertex).transpose()));
  const double iodPx = (scene.camera.project(pose0.apply(restHead.row(vr).transpose())) -
                        scene.camera.project(pose0.apply(restHead.row(vl).transpose())))
                           .norm();

  EvaluationResult r;
  r.caseName = c.name;
  r.poseSource = opt.poseFromTruth ? "truth" : opt.tracker;
  std::vector<double> err, errMoving, cross, poseErr;
  std::vector<std::vector<double>> perFeature(extendedFeaturePoints().size());
  std::vector<std::pair<std::string, Slope>> slopes;
  Slope allSlope;
  std::vector<Slope> featureSlopes(extendedFeaturePoints().size());
  std::map<std::string, std::vector<Slope>> kindFeatureSlopes;
  OneEuroSettings filter;
  cv::RNG noise(12345);
  while (auto f = source.next()) {
    ++r.frames;
    if (opt.sensorNoiseGrey > 0) {
      cv::Mat n(f->image.size(), CV_16SC3);
      noise.fill(n, cv::RNG::NORMAL, 0, opt.sensorNoiseGrey);
      cv::Mat noisy;
      cv::add(f->image, n, noisy, cv::noArray(), f->image.type());
      f->image = noisy;
    }
    const auto def = deformedAt(f->index);
    const Positions h = def ? head.headVertices(&*def) : restHead;
    const Analysis a = analyser.analyse(*f, opt.smoothing, filter);
    if (opt.onAnalysedFrame) opt.onAnalysedFrame(f->index, analyser, a);
    r.maxRotationDeg = std::max(r.maxRotationDeg, rotationErrorDeg(*f->truePose, pose0));
    if (a.status == CloneStatus::Lost) ++r.lostFrames;
    if (a.status != CloneStatus::Tracking) continue;
    ++r.measuredFrames;
    if (!opt.poseFromTruth) {
      // The tracker's rotation is relative to its first frame; so is the truth's here.
      const HeadPose relTrue{f->truePose->rotation * pose0.rotation.conjugate(), Eigen::Vector3d::Zero()};
      const HeadPose relEst{a.pose.rotation * a.neutralPose.rotation.conjugate(), Eigen::Vector3d::Zero()};
      poseErr.push_back(rotationErrorDeg(relTrue, relEst));
    }
    FramePoseDiagnostics d;
    d.index = f->index;
    double scale = 1;
    if (!opt.poseFromTruth) {
      const HeadPose motionTrue = *f->truePose * pose0.inverse();
      const HeadPose motionEst = a.facePose * a.neutralPose.inverse();  // what the frame was stabilised with
      d.rotationError = HeadPose{motionEst.rotation * motionTrue.rotation.conjugate(), Eigen::Vector3d::Zero()}.euler();
      // One camera cannot see scale: the tracker's world is the true one scaled about the
      // camera centre (its cylinder's front against the true nose tip, which is where the
      // face prior is placed), so its motion is applied to the scaled face points.
      const HeadTracker* tr = analyser.tracker();
      if (tr)
        scale = a.neutralPose.apply(Eigen::Vector3d(0, 0, -tr->cylinder().radius)).z() /
                pose0.apply(Eigen::Vector3d(0, 0, -ao.truthCylinder.radius)).z();
      for (const Eigen::Vector3d& c : neutralCam) {
        const Eigen::Vector3d pt = motionTrue.apply(c), pe = motionEst.apply(scale * c) / scale;
        d.faceShiftMm += (pe - pt) / double(neutralCam.size());
        d.reprojectionPct += 100 * (scene.camera.project(pe) - scene.camera.project(pt)).norm() / iodPx / double(neutralCam.size());
      }
    }
    const size_t crossBefore = cross.size();
    std::string active;  // the expressions of this frame, for the gain per kind
    for (const auto& s : c.expressions)
      if (segmentEnvelope(s, f->index) > 0) active += (active.empty() ? "" : "+") + s.name;
    auto slope = std::find_if(slopes.begin(), slopes.end(), [&](const auto& p) { return p.first == active; });
    if (!active.empty() && slope == slopes.end()) slope = slopes.insert(slopes.end(), std::pair<std::string, Slope>(active, Slope{}));
    for (const auto& cr : rig.correspondences) {
      const Eigen::Vector2d truth = ((h.row(cr.vertex) - restHead.row(cr.vertex)) / iod).head<2>().transpose();
      const Eigen::Vector2d got = a.dv.row(cr.feature).head<2>().transpose();
      const double e = 100 * (got - truth).norm();
      err.push_back(e);
      perFeature[size_t(cr.feature)].push_back(e);
      if (100 * truth.norm() > 1.0) {
        errMoving.push_back(e);
        allSlope.num += got.dot(truth);
        allSlope.den += truth.squaredNorm();
        featureSlopes[size_t(cr.feature)].num += got.dot(truth);
        featureSlopes[size_t(cr.feature)].den += truth.squaredNorm();
        if (slope != slopes.end()) {
          slope->second.num += got.dot(truth);
          slope->second.den += truth.squaredNorm();
          auto& kf = kindFeatureSlopes[active];
          kf.resize(extendedFeaturePoints().size());
          kf[size_t(cr.feature)].num += got.dot(truth);
          kf[size_t(cr.feature)].den += truth.squaredNorm();
        }
      }
      if (100 * truth.norm() < 0.5) cross.push_back(100 * got.norm());
    }
    if (opt.onMeasuredFrame) opt.onMeasuredFrame(f->index, a.dv, active);
    if (!opt.poseFromTruth) {
      for (size_t k = crossBefore; k < cross.size(); ++k) d.crossTalkPct += cross[k] / double(cross.size() - crossBefore);
      r.perFrame.push_back(d);
      r.trackerScale = scale;
    }
  }
  r.meanErrorPct = mean(err);
  r.p95ErrorPct = percentile(err, 0.95);
  r.maxErrorPct = err.empty() ? 0 : *std::max_element(err.begin(), err.end());
  r.meanErrorMovingPct = mean(errMoving);
  r.meanCrossTalkPct = mean(cross);
  r.p95CrossTalkPct = percentile(cross, 0.95);
  r.maxCrossTalkPct = cross.empty() ? 0 : *std::max_element(cross.begin(), cross.end());
  r.meanPoseErrorDeg = mean(poseErr);
  for (const auto& v : perFeature) r.meanErrorPerFeaturePct.push_back(mean(v));
  for (const auto& [name, sl] : slopes) {
    r.gainPerExpression.push_back({name, sl.value()});
    std::vector<double> perFeatureGain;
    for (const Slope& fs : kindFeatureSlopes[name]) perFeatureGain.push_back(fs.value());
    r.gainPerExpressionFeature.push_back({name, perFeatureGain});
  }
  r.gain = allSlope.value();
  for (const Slope& sl : featureSlopes) r.gainPerFeature.push_back(sl.value());
  return r;
}

}  // namespace fc
