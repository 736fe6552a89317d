// Detection + feature-point initialisation per 640×480 frame (issue 4: it runs once per track
// and on re-detection; the goal is ≤ 10 ms). The frame is the astronaut photo (in the repo)
// scaled to 480 rows on a 640-wide grey canvas: one face ~90 px wide, as a webcam at arm's
// length gives.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iterator>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/detect/blazeface_detector.h"
#include "core/detect/cascade_face_detector.h"
#include "core/detect/cnn_landmarks.h"
#include "core/detect/face_detector.h"
#include "core/detect/feature_point_init.h"
#include "core/detect/landmark_net.h"
#include "core/detect/skin_pca_face_detector.h"

namespace {

// kWarmUp: a cv::dnn::Net sets itself up on its first forward pass (hundreds of ms), and each
// benchmark below makes its own detector or net; one call before the timed loop keeps that
// set-up out of the figures (at --benchmark_min_time=0.5 it added 2–5 ms to each).

// The astronaut photo scaled to `rows` × `rows` on a grey 4:3 canvas `rows` high.
cv::Mat astronautFrame(int rows) {
  const cv::Mat photo = cv::imread(std::string(FC_SOURCE_RESOURCE_DIR) + "/avatars/astronaut_face/astronaut.png");
  if (photo.empty()) throw std::runtime_error("astronaut.png not found");
  const int cols = rows * 4 / 3;
  cv::Mat scaled, canvas(rows, cols, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::resize(photo, scaled, cv::Size(rows, rows), 0, 0, rows < photo.rows ? cv::INTER_AREA : cv::INTER_LINEAR);
  scaled.copyTo(canvas(cv::Rect((cols - rows) / 2, 0, rows, rows)));
  return canvas;
}

const cv::Mat& frame640x480() {
  static const cv::Mat f = astronautFrame(480);
  return f;
}

// The benchmark frame's face as BlazeFace (its defaults) finds it, found once; nullptr, after
// telling the benchmark why, when there is none.
const fc::FaceCandidate* blazeFaceOf(benchmark::State& state) {
  static const std::vector<fc::FaceCandidate> faces = fc::BlazeFaceDetector().detect(frame640x480());
  if (faces.empty()) state.SkipWithError("no face");
  return faces.empty() ? nullptr : &faces.front();
}

// Arguments: smallest face (% of the image height), pyramid step (× 100), 1 = LBP cascade.
void BM_CascadeDetect(benchmark::State& state) {
  fc::CascadeFaceDetector det(state.range(2) ? "lbpcascades/lbpcascade_frontalface.xml" : "");
  det.minFaceFraction = state.range(0) / 100.0;
  det.scaleStep = state.range(1) / 100.0;
  size_t faces = 0;
  for (auto _ : state) faces = det.detect(frame640x480()).size();
  state.counters["faces"] = double(faces);
}
BENCHMARK(BM_CascadeDetect)
    ->Args({10, 120, 0})
    ->Args({6, 120, 0})
    ->Args({15, 120, 0})
    ->Args({10, 110, 0})
    ->Args({10, 120, 1})
    ->Unit(benchmark::kMillisecond);

void BM_SkinPcaDetect(benchmark::State& state) {
  auto det = fc::SkinPcaFaceDetector::fromResources();
  size_t faces = 0;
  for (auto _ : state) faces = det.detect(frame640x480()).size();
  state.counters["faces"] = double(faces);
}
BENCHMARK(BM_SkinPcaDetect)->Unit(benchmark::kMillisecond);

// Arguments: smallest face (% of the image height; 13 = the default, two windows on
// 640×480; 18 = one letterboxed window), 1 = re-frame each face for its keypoints, 1 = the
// letterbox first (the defaults: 13, 0, 1).
void BM_BlazeFaceDetect(benchmark::State& state) {
  fc::BlazeFaceDetector det;
  det.minFaceFraction = state.range(0) / 100.0;
  det.refineKeypoints = state.range(1) != 0;
  det.largeFacesFirst = state.range(2) != 0;
  size_t faces = det.detect(frame640x480()).size();  // warm-up: see kWarmUp
  for (auto _ : state) faces = det.detect(frame640x480()).size();
  state.counters["faces"] = double(faces);
  state.counters["windows"] = double(det.windows(frame640x480().size()).size());
}
BENCHMARK(BM_BlazeFaceDetect)
    ->Args({13, 0, 1})
    ->Args({13, 0, 0})
    ->Args({13, 1, 0})
    ->Args({18, 0, 0})
    ->Args({18, 1, 0})
    ->Args({10, 0, 0})
    ->Args({6, 0, 0})
    ->Unit(benchmark::kMillisecond);

// Feature points from a BlazeFace detection (keypoint alignment + part templates).
void BM_InitFeaturePointsFromKeypoints(benchmark::State& state) {
  const fc::FaceCandidate* face = blazeFaceOf(state);
  if (!face) return;
  fc::FeatureInitOptions o;
  o.landmarks = fc::LandmarkMethod::Geometric;
  for (auto _ : state) benchmark::DoNotOptimize(fc::initFeaturePoints(frame640x480(), *face, o));
}
BENCHMARK(BM_InitFeaturePointsFromKeypoints)->Unit(benchmark::kMillisecond);

// Feature points in a known box: 0 = proportions only, 1 = + eye cascade, 2 = + part templates.
void BM_InitFeaturePoints(benchmark::State& state) {
  fc::CascadeFaceDetector det;
  const auto faces = det.detect(frame640x480());
  if (faces.empty()) {
    state.SkipWithError("no face");
    return;
  }
  fc::FeatureInitOptions o;
  o.landmarks = fc::LandmarkMethod::Geometric;
  o.useEyeAlignment = state.range(0) >= 1;
  o.refineEyes = o.refineMouth = state.range(0) >= 2;
  for (auto _ : state) benchmark::DoNotOptimize(fc::initFeaturePoints(frame640x480(), faces.front().box, o));
}
BENCHMARK(BM_InitFeaturePoints)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// One forward pass of the 68-point landmark network on the BlazeFace face's crop. Arguments:
// the layout (landmark_net.h): pad_mode SAME instead of Padding layers, running 2-input sums,
// small depthwise maps padded to OpenCV's fast size (1, 1, 1 = the default; 0, 0, 0 = the first layout).
void BM_LandmarkNetForward(benchmark::State& state) {
  const fc::FaceCandidate* face = blazeFaceOf(state);
  if (!face) return;
  fc::LandmarkNetLayout layout;
  layout.samePadMode = state.range(0) != 0;
  layout.runningSums = state.range(1) != 0;
  layout.padSmallDepthwise = state.range(2) != 0;
  fc::LandmarkNet68 net({}, layout);
  const cv::Rect2f crop = fc::landmarkCropFromBox(face->box);
  benchmark::DoNotOptimize(net.run(frame640x480(), crop));  // warm-up: see kWarmUp
  for (auto _ : state) benchmark::DoNotOptimize(net.run(frame640x480(), crop));
}
BENCHMARK(BM_LandmarkNetForward)
    ->Args({1, 1, 1})
    ->Args({1, 1, 0})
    ->Args({0, 0, 0})
    ->Args({1, 0, 0})
    ->Args({0, 1, 0})
    ->Unit(benchmark::kMillisecond);

// Feature points from the landmark network. Arguments: mirrored second opinion, second pass
// (1, 0 = the default: one batch of two crops; 1, 1 = four forward passes).
void BM_InitFeaturePointsCnn(benchmark::State& state) {
  const fc::FaceCandidate* face = blazeFaceOf(state);
  if (!face) return;
  fc::FeatureInitOptions o;
  o.landmarks = fc::LandmarkMethod::Cnn;
  o.cnnMirror = state.range(0) != 0;
  o.cnnSecondPass = state.range(1) != 0;
  benchmark::DoNotOptimize(fc::initFeaturePoints(frame640x480(), *face, o));  // warm-up: see kWarmUp
  for (auto _ : state) benchmark::DoNotOptimize(fc::initFeaturePoints(frame640x480(), *face, o));
}
BENCHMARK(BM_InitFeaturePointsCnn)->Args({1, 1})->Args({0, 1})->Args({1, 0})->Args({0, 0})->Unit(benchmark::kMillisecond);

// The network's points (with its mirror) by frame size: argument = frame height (4:3, the face
// scaling with it: box ≈ 90 px at 480 rows, ≈ 270 px at 1440, where the crop is first reduced
// by area averaging).
void BM_InitFeaturePointsCnnByFrameSize(benchmark::State& state) {
  const cv::Mat frame = astronautFrame(int(state.range(0)));
  const auto faces = fc::BlazeFaceDetector().detect(frame);
  if (faces.empty()) {
    state.SkipWithError("no face");
    return;
  }
  benchmark::DoNotOptimize(fc::initFeaturePoints(frame, faces.front()));  // warm-up: see kWarmUp
  for (auto _ : state) benchmark::DoNotOptimize(fc::initFeaturePoints(frame, faces.front()));
  state.counters["box"] = faces.front().box.width;
}
BENCHMARK(BM_InitFeaturePointsCnnByFrameSize)->Arg(480)->Arg(960)->Arg(1440)->Unit(benchmark::kMillisecond);

// The headline figure: what the tracker pays to (re)start: a detector + feature points.
// Argument: a row of kStartSettings (0 = the library defaults, as the tracker runs them).
struct StartSetting {
  const char* label;
  fc::DetectorKind detector;
  int largeFacesFirst, reFrame;  // BlazeFace only; -1 = the library default
  fc::LandmarkMethod landmarks;
  bool mirror;
};
const StartSetting kStartSettings[] = {
    {"defaults", fc::DetectorKind::BlazeFace, -1, -1, fc::LandmarkMethod::Cnn, true},
    {"defaults, network without mirror", fc::DetectorKind::BlazeFace, -1, -1, fc::LandmarkMethod::Cnn, false},
    {"previous defaults: two windows + re-framing + network", fc::DetectorKind::BlazeFace, 0, 1, fc::LandmarkMethod::Cnn, true},
    {"two windows + network", fc::DetectorKind::BlazeFace, 0, 0, fc::LandmarkMethod::Cnn, true},
    {"letterbox first + re-framing + network", fc::DetectorKind::BlazeFace, 1, 1, fc::LandmarkMethod::Cnn, true},
    {"two windows + re-framing + geometric", fc::DetectorKind::BlazeFace, 0, 1, fc::LandmarkMethod::Geometric, true},
    {"Haar cascade + geometric", fc::DetectorKind::Cascade, -1, -1, fc::LandmarkMethod::Geometric, true},
};

void BM_DetectAndInitFeaturePoints(benchmark::State& state) {
  const StartSetting& s = kStartSettings[state.range(0)];
  state.SetLabel(s.label);
  auto det = fc::makeFaceDetector(s.detector);
  if (auto* blaze = dynamic_cast<fc::BlazeFaceDetector*>(det.get())) {
    if (s.largeFacesFirst >= 0) blaze->largeFacesFirst = s.largeFacesFirst != 0;
    if (s.reFrame >= 0) blaze->refineKeypoints = s.reFrame != 0;
  }
  fc::FeatureInitOptions o;
  o.landmarks = s.landmarks;
  o.cnnMirror = s.mirror;
  size_t faces = 0;
  if (const auto warm = det->detect(frame640x480()); !warm.empty())  // warm-up: see kWarmUp
    benchmark::DoNotOptimize(fc::initFeaturePoints(frame640x480(), warm.front(), o));
  for (auto _ : state) {
    const auto found = det->detect(frame640x480());
    faces = found.size();
    if (!found.empty()) benchmark::DoNotOptimize(fc::initFeaturePoints(frame640x480(), found.front(), o));
  }
  state.counters["faces"] = double(faces);
}
BENCHMARK(BM_DetectAndInitFeaturePoints)
    ->DenseRange(0, int(std::size(kStartSettings)) - 1)
    ->Unit(benchmark::kMillisecond);

// Re-detection near the last box (BlazeFaceDetector::detectNear: one window, re-framed
// keypoints) + feature points. Argument: 1 = the network with its mirror (the default), 0 = without.
void BM_RedetectNearAndInitFeaturePoints(benchmark::State& state) {
  const fc::FaceCandidate* first = blazeFaceOf(state);
  if (!first) return;
  fc::BlazeFaceDetector det;
  fc::FeatureInitOptions o;
  o.cnnMirror = state.range(0) != 0;
  benchmark::DoNotOptimize(fc::initFeaturePoints(frame640x480(), *first, o));  // warm-up: see kWarmUp
  benchmark::DoNotOptimize(det.detectNear(frame640x480(), first->box));
  size_t faces = 0;
  for (auto _ : state) {
    const auto found = det.detectNear(frame640x480(), first->box);
    faces = found.size();
    if (!found.empty()) benchmark::DoNotOptimize(fc::initFeaturePoints(frame640x480(), found.front(), o));
  }
  state.counters["faces"] = double(faces);
}
BENCHMARK(BM_RedetectNearAndInitFeaturePoints)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  // One core, like the figures in shared/notes/users.md (and OpenCV's worker threads would
  // hide their time from the CPU column). FC_BENCH_THREADS=n for the multi-threaded figure
  // (then compare wall times).
  const char* threads = std::getenv("FC_BENCH_THREADS");
  cv::setNumThreads(threads && *threads ? std::atoi(threads) : 1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
