// Head-pose tracking figures (issue 5): frames per second at 640×480 for the CHM tracker and
// the feature baseline in one run, and the accuracy of both on every scripted synthetic case
// (OpenCV-projected astronaut face, exact ground truth) as benchmark counters.
//   fc_track_bench --benchmark_filter=Fps          speed only
//   fc_track_bench --benchmark_filter=Accuracy     the accuracy table (slow: ~2×2300 frames)
// With FC_TRACK_REPORT_DIR=<dir>, the accuracy runs also write <dir>/head-pose-accuracy.md
// (the table of docs/head-pose.md) and <dir>/head-pose-combined.png (estimated vs true angles).
#include "core/detect/face_detector.h"
#include "core/detect/feature_point_init.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/track/cylinder_head_tracker.h"
#include "core/track/face_relief.h"
#include "core/track/feature_head_tracker.h"
#include "core/track/initial_cylinder.h"
#include "core/track/synthetic_evaluation.h"

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>

namespace {

constexpr double kAstronautWidthMm = 135;  // the mesh's width: the scale both trackers assume
// The width of the part of it the started cylinder spans (the trackers' faceWidthMm).
constexpr double kStartWidthMm = fc::kSilhouetteBoxCylinderShare * kAstronautWidthMm;

struct Scene {
  fc::PinholeCamera cam = fc::PinholeCamera::forImage(640, 480);
  fc::ProjectedFace face = fc::makeProjectedFace(fc::loadAvatarMesh(fc::builtinAvatarPath()));
  cv::Mat background = fc::trackingTestBackground(cv::Size(640, 480));
};
const Scene& scene() {
  static const Scene s;
  return s;
}

std::unique_ptr<fc::HeadTracker> makeTracker(const std::string& method) {
  if (method == "chm") {
    // The runs start from the face detector through initialCylinder, as `facecloner track`
    // does; the cylinder spans about 0.88 of the mesh's 135 mm width.
    fc::ChmOptions o;
    o.faceWidthMm = fc::kSilhouetteBoxCylinderShare * kAstronautWidthMm;
    return std::make_unique<fc::CylinderHeadTracker>(scene().cam, o);
  }
  fc::FeatureOptions o;
  o.faceWidthMm = fc::kSilhouetteBoxCylinderShare * kAstronautWidthMm;
  return std::make_unique<fc::FeatureHeadTracker>(scene().cam, o);
}

// --- speed: pose alone (frames pre-rendered; a periodic motion so the loop wraps smoothly)
void trackFps(benchmark::State& state, const std::string& method, bool relief = false) {
  const Scene& s = scene();
  const fc::SyntheticCase c = fc::makeSyntheticCase("combined", s.face, s.cam, 60);
  std::vector<cv::Mat> frames;
  for (int k = 0; k < 60; ++k) frames.push_back(fc::renderSyntheticFrame(c, k, s.face, s.cam, s.background));
  auto tracker = makeTracker(method);
  const auto faces = fc::makeFaceDetector()->detect(frames[0]);  // as `facecloner track` starts
  if (faces.empty()) tracker->initialise(frames[0], fc::faceBoxAt(s.face, c.truth[0], s.cam));
  else if (relief)  // from the feature points, with the face's relief (face_relief.h)
    tracker->initialise(frames[0], fc::initialCylinder(faces[0], fc::initFeaturePoints(frames[0], faces[0]).points, s.cam,
                                                       kStartWidthMm, 0, fc::defaultFaceRelief()));
  else tracker->initialise(frames[0], fc::initialCylinder(faces[0], s.cam, kStartWidthMm));
  int k = 1, lost = 0;
  for (auto _ : state) {
    const fc::TrackResult r = tracker->track(frames[k]);
    lost += r.status == fc::TrackStatus::Lost;
    benchmark::DoNotOptimize(r.pose);
    k = (k + 1) % int(frames.size());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["lost"] = lost;
}
void BM_Fps_Chm(benchmark::State& st) { trackFps(st, "chm"); }
void BM_Fps_Features(benchmark::State& st) { trackFps(st, "features"); }
void BM_Fps_ChmRelief(benchmark::State& st) { trackFps(st, "chm", true); }
BENCHMARK(BM_Fps_Chm)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Fps_ChmRelief)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Fps_Features)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// --- the CHM's per-frame pyramid: only the face's region is converted and reduced.
// Args: frame width (height 3/4 of it), 1 = the whole frame as the region (what every frame
// cost before the region), 0 = a 300×360 face region plus the tracker's 40 px search margin.
void BM_TrackingPyramid(benchmark::State& state) {
  const int w = int(state.range(0)), h = w * 3 / 4;
  cv::Mat frame(h, w, CV_8UC3);
  cv::randu(frame, cv::Scalar::all(0), cv::Scalar::all(255));
  const fc::PinholeCamera cam = fc::PinholeCamera::forImage(w, h);
  const cv::Rect face(w / 2 - 150 - 40, h / 2 - 180 - 40, 300 + 80, 360 + 80);
  const cv::Rect roi = state.range(1) ? cv::Rect(0, 0, w, h) : face;
  for (auto _ : state) benchmark::DoNotOptimize(fc::buildTrackingPyramid(frame, cam, 3, roi));
}
BENCHMARK(BM_TrackingPyramid)->Args({640, 1})->Args({640, 0})->Args({1280, 1})->Args({1280, 0})->Args({1920, 1})->Args({1920, 0})->Unit(benchmark::kMicrosecond);

// --- the template's sampling (every frame's dynamic update): one ray per pixel of the face
// box and level, into the bare cylinder (arg 0, a quadratic) or the face's relief (arg 1, a
// march and a bisection per ray).
void BM_SampleTemplate(benchmark::State& state) {
  const Scene& s = scene();
  const fc::SyntheticCase c = fc::makeSyntheticCase("combined", s.face, s.cam, 60);
  const cv::Mat frame = fc::renderSyntheticFrame(c, 0, s.face, s.cam, s.background);
  fc::CylinderFit fit =
      fc::fitCylinderToFaceBox(fc::faceBoxAt(s.face, c.truth[0], s.cam), s.cam, kStartWidthMm, 0, fc::kSilhouetteBoxCylinderShare);
  if (state.range(0)) fit.cylinder.relief = fc::defaultFaceRelief();
  const fc::TrackingPyramid pyr =
      fc::buildTrackingPyramid(frame, s.cam, 3, fc::projectedFaceRect(fit.cylinder, fit.pose, s.cam, 4));
  size_t points = 0;
  for (auto _ : state) {
    const fc::CylinderTemplate t = fc::sampleCylinderTemplate(pyr, fit.cylinder, fit.pose);
    points = t.levels[0].points.size();
    benchmark::DoNotOptimize(t);
  }
  state.counters["level0_points"] = double(points);
}
BENCHMARK(BM_SampleTemplate)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// --- accuracy
std::map<std::string, fc::CaseRun>& runs() {
  static std::map<std::string, fc::CaseRun> r;
  return r;
}

cv::Mat plotAngles(const fc::CaseRun& chm, const fc::CaseRun& feat) {
  const int W = 900, H = 600, rowH = H / 3, left = 60;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const char* names[3] = {"yaw", "pitch", "roll"};
  const int n = int(chm.truth.size());
  const double range = 60;  // ±60° per row
  for (int a = 0; a < 3; ++a) {
    const int y0 = a * rowH + rowH / 2;
    cv::line(img, {left, y0}, {W - 10, y0}, cv::Scalar(200, 200, 200));
    cv::putText(img, names[a], {5, y0 + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0));
    for (double g : {-45.0, 45.0}) {
      const int gy = y0 - int(g / range * rowH / 2);
      cv::line(img, {left, gy}, {W - 10, gy}, cv::Scalar(235, 235, 235));
      cv::putText(img, g > 0 ? "+45" : "-45", {left - 35, gy + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.35, cv::Scalar(120, 120, 120));
    }
    auto value = [&](const fc::EulerDeg& e) { return a == 0 ? e.yaw : a == 1 ? e.pitch : e.roll; };
    auto draw = [&](const std::vector<fc::EulerDeg>& v, cv::Scalar col, int thick) {
      for (int k = 1; k < n && k < int(v.size()); ++k) {
        const cv::Point p0(left + (k - 1) * (W - left - 10) / (n - 1), y0 - int(value(v[k - 1]) / range * rowH / 2));
        const cv::Point p1(left + k * (W - left - 10) / (n - 1), y0 - int(value(v[k]) / range * rowH / 2));
        cv::line(img, p0, p1, col, thick, cv::LINE_AA);
      }
    };
    draw(chm.truth, cv::Scalar(0, 0, 0), 2);
    draw(feat.estimated, cv::Scalar(0, 140, 255), 1);
    draw(chm.estimated, cv::Scalar(200, 80, 0), 1);
  }
  cv::putText(img, "combined case: truth (black), CHM (blue), feature baseline (orange); frames ->", {left, H - 8},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0));
  return img;
}

void writeReport() {
  const char* dir = std::getenv("FC_TRACK_REPORT_DIR");
  if (!dir) return;
  std::ofstream md(std::string(dir) + "/head-pose-accuracy.md");
  md << "| case | method | yaw mean/max | pitch mean/max | roll mean/max | rotation mean/max | translation mean/max (mm) "
        "| lost | final rot. | to recover |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& name : fc::syntheticCaseNames())
    for (const char* m : {"chm", "features"}) {
      const auto it = runs().find(name + "/" + m);
      if (it == runs().end()) continue;
      const auto& s = it->second.stats;
      char row[512];
      std::snprintf(row, sizeof row,
                    "| %s | %s | %.2f / %.2f | %.2f / %.2f | %.2f / %.2f | %.2f / %.2f | %.1f / %.1f | %d | %.2f | %s |\n",
                    name.c_str(), m, s.meanYaw, s.maxYaw, s.meanPitch, s.maxPitch, s.meanRoll, s.maxRoll,
                    s.meanRotation, s.maxRotation, s.meanTranslation, s.maxTranslation, s.lostFrames, s.finalRotation,
                    it->second.occluderLeavesAt < 0 ? "–"
                    : it->second.framesToRecover < 0 ? "never"
                                                     : std::to_string(it->second.framesToRecover).c_str());
      md << row;
    }
  const auto c = runs().find("combined/chm"), f = runs().find("combined/features");
  if (c != runs().end() && f != runs().end())
    cv::imwrite(std::string(dir) + "/head-pose-combined.png", plotAngles(c->second, f->second));
}

void accuracy(benchmark::State& state, const std::string& name, const std::string& method) {
  const Scene& s = scene();
  const fc::SyntheticCase c = fc::makeSyntheticCase(name, s.face, s.cam);
  // The default detector through initialCylinder, as `facecloner track` starts.
  const auto faces = fc::makeFaceDetector()->detect(fc::renderSyntheticFrame(c, 0, s.face, s.cam, s.background));
  if (faces.empty()) {
    state.SkipWithError("the face detector finds no face in frame 0");
    return;
  }
  fc::CaseRun run;
  for (auto _ : state) {
    auto tracker = makeTracker(method);
    run = fc::runSyntheticCase(*tracker, c, s.face, s.cam, s.background, fc::initialCylinder(faces[0], s.cam, kStartWidthMm));
  }
  const auto& st = run.stats;
  state.counters["yaw_mean"] = st.meanYaw;
  state.counters["pitch_mean"] = st.meanPitch;
  state.counters["roll_mean"] = st.meanRoll;
  state.counters["rot_max"] = st.maxRotation;
  state.counters["trans_mean_mm"] = st.meanTranslation;
  state.counters["lost"] = st.lostFrames;
  state.counters["final_rot"] = st.finalRotation;
  if (run.occluderLeavesAt >= 0) state.counters["to_recover"] = run.framesToRecover;
  runs()[name + "/" + method] = run;
  writeReport();
}

const int kRegistered = [] {
  for (const auto& name : fc::syntheticCaseNames())
    for (const char* m : {"chm", "features"})
      benchmark::RegisterBenchmark(("BM_Accuracy/" + name + "/" + m).c_str(),
                                   [name, m](benchmark::State& st) { accuracy(st, name, m); })
          ->Iterations(1)
          ->Unit(benchmark::kSecond);
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
