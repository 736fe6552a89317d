// Google Benchmark figures for the cloning stages on one core (issue 6): the stabilising warp
// (and the tracker-to-prior motion transfer before it),
// LK feature tracking, δv (eq. 13–16), the One-Euro filter and the RBF deformation of the
// default rig and of a ~113k-vertex Loop-subdivided one. Frames come from core/track's
// OpenCV-only projected-face renderer (no X display needed), 640×480, head turned 10°.
// The end-to-end pipeline with the CHM tracker is `facecloner bench` (needs fc_render).
#include "core/clone/animation_parameters.h"
#include "core/clone/face_shape_prior.h"
#include "core/clone/feature_tracker.h"
#include "core/clone/known_expressions.h"
#include "core/clone/one_euro_filter.h"
#include "core/clone/retargeter.h"
#include "core/clone/stabilised_face.h"
#include "core/features/feature_points.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/subdivide_mesh.h"
#include "core/rig/update_rig.h"
#include "core/track/synthetic_face_sequence.h"

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include <memory>

namespace fc {
namespace {

struct Scene {
  AvatarMesh mesh = loadAvatarMesh(builtinAvatarPath());
  Rig rig = makeRig(mesh, builtinAvatarPath().string(),
                    seedCorrespondences(mesh.vertexCount(), landmarksPathFor(builtinAvatarPath())), WidthRule::Constant);
  ProjectedFace face = makeProjectedFace(mesh, 60);
  PinholeCamera cam = PinholeCamera::forImage(640, 480);
  HeadPose neutral = HeadPose::fromEuler({}, Eigen::Vector3d(0, 0, 500));
  HeadPose turned = HeadPose::fromEuler({10, 3, 0}, Eigen::Vector3d(5, 0, 500));
  FaceShapePrior prior = defaultFaceShapePrior();
  cv::Mat grey0, grey1;
  std::vector<cv::Point2f> points;
  std::unique_ptr<StabilisedFace> stab;
  std::vector<cv::Point2f> neutralStab;

  Scene() {
    const cv::Mat bg = trackingTestBackground(cv::Size(640, 480));
    cv::Mat f0 = bg.clone(), f1 = bg.clone();
    drawProjectedFace(face, neutral, cam, f0);
    drawProjectedFace(face, turned, cam, f1);
    cv::cvtColor(f0, grey0, cv::COLOR_BGR2GRAY);
    cv::cvtColor(f1, grey1, cv::COLOR_BGR2GRAY);
    points.assign(extendedFeaturePoints().size(), cv::Point2f(NAN, NAN));
    for (const auto& c : rig.correspondences) {
      const Eigen::Vector2d p = cam.project(neutral.apply(face.vertices[size_t(c.vertex)]));
      points[size_t(c.feature)] = cv::Point2f(float(p.x()), float(p.y()));
    }
    CylinderModel cyl;
    cyl.radius = 100;
    cyl.halfHeight = 130;
    stab = std::make_unique<StabilisedFace>(cyl, neutral, cam, cv::Rect2d(faceBoxAt(face, neutral, cam)), points, &prior);
    for (const auto& p : points) neutralStab.push_back(std::isfinite(p.x) ? stab->toStabilised(p) : p);
  }
};

Scene& scene() {
  static Scene s;
  return s;
}

void BM_StabilisingWarp(benchmark::State& st) {
  Scene& s = scene();
  cv::Mat out;
  for (auto _ : st) {
    s.stab->warp(s.grey1, s.turned, out);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(BM_StabilisingWarp)->Unit(benchmark::kMillisecond);

// The tracker's pose turned into the face prior's (StabilisedFace::facePose), once per frame.
void BM_MotionTransfer(benchmark::State& st) {
  Scene& s = scene();
  for (auto _ : st) benchmark::DoNotOptimize(s.stab->facePose(s.turned));
  st.counters["pairs"] = s.stab->motionTransfer().pairCount();
}
BENCHMARK(BM_MotionTransfer)->Unit(benchmark::kMicrosecond);

// Arg: the high-pass sigma (FeatureTrackOptions::highPassSigma; 0 = LK on the raw image).
void BM_FeatureTrackingLK(benchmark::State& st) {
  Scene& s = scene();
  cv::Mat n, cur;
  s.stab->warp(s.grey0, s.neutral, n);
  s.stab->warp(s.grey1, s.turned, cur);
  FeatureTrackOptions o;
  o.highPassSigma = double(st.range(0));
  FeatureTracker t(o);
  t.reset(n, s.neutralStab);
  for (auto _ : st) benchmark::DoNotOptimize(t.track(cur).data());
  int anchored = 0;
  for (const auto& p : t.points()) anchored += p.source == TrackedPoint::Source::Anchored;
  st.counters["anchored"] = anchored;
}
BENCHMARK(BM_FeatureTrackingLK)->Arg(0)->Arg(3)->Unit(benchmark::kMillisecond);

void BM_AnimationParameters(benchmark::State& st) {
  Scene& s = scene();
  std::vector<TrackedPoint> tracked(s.neutralStab.size());
  for (size_t i = 0; i < tracked.size(); ++i) tracked[i].position = s.neutralStab[i] + cv::Point2f(1.5f, -0.5f);
  const double iod = faceInterOcularMm(*s.stab, s.neutralStab);
  for (auto _ : st) benchmark::DoNotOptimize(expressionDisplacements(*s.stab, s.neutralStab, tracked, iod).data());
}
BENCHMARK(BM_AnimationParameters)->Unit(benchmark::kMicrosecond);

void BM_OneEuroFilter16Points(benchmark::State& st) {
  OneEuroFilterBank f;
  Eigen::MatrixXd x = Eigen::MatrixXd::Random(16, 3);
  double t = 0;
  for (auto _ : st) benchmark::DoNotOptimize(f.filter(x, t += 1.0 / 30).data());
}
BENCHMARK(BM_OneEuroFilter16Points)->Unit(benchmark::kMicrosecond);

void deformBench(benchmark::State& st, int levels) {
  Scene& s = scene();
  const AvatarMesh m = levels > 0 ? loopSubdivide(s.mesh, levels) : s.mesh;
  const Rig rig = levels > 0 ? makeRig(m, "subdivided", s.rig.correspondences, WidthRule::Constant) : s.rig;
  const Retargeter r(rig, m);
  const FeatureTable dv = knownExpression("smile", s.rig, s.mesh.positions()) / r.interOcular();
  PositionsF out;
  for (auto _ : st) {
    r.deform(r.centreDisplacements(dv, {}), out);
    benchmark::DoNotOptimize(out.data());
  }
  st.counters["vertices"] = m.vertexCount();
}
void BM_RetargetDefaultRig(benchmark::State& st) { deformBench(st, 0); }
void BM_RetargetSubdividedRig(benchmark::State& st) { deformBench(st, 4); }
BENCHMARK(BM_RetargetDefaultRig)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RetargetSubdividedRig)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fc

BENCHMARK_MAIN();
