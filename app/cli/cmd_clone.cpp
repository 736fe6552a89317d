// `facecloner clone`: run the cloning pipeline (core/clone) on a video, an image folder or a
// camera and write per-frame pose + δv (JSON and CSV) and optionally the deformed meshes.
// `facecloner bench`: the whole pipeline on a rendered synthetic sequence, figures as JSON
// (and the ground-truth accuracy with --accuracy). Both commands live here because files
// named cmd_<module>.cpp are compiled only when that module is built.
#include "app/cli/args.h"
#include "app/cli/command.h"
#include "core/clone/clone_evaluation.h"
#include "core/clone/clone_pipeline.h"
#include "core/clone/clone_recorder.h"
#include "core/clone/image_sequence_source.h"
#include "core/clone/video_frame_source.h"
#include "core/synth/scripted_scene.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/mesh/save_avatar_mesh.h"
#include "core/rig/rig_io.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/subdivide_mesh.h"
#include "core/rig/update_rig.h"
#ifdef FC_HAVE_RENDER
#include "ui/render/vtk_synthetic_renderer.h"
#endif

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <ctime>
#include <numeric>
#include <unistd.h>

namespace fc::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// CPU seconds used by every thread of this process. On a shared machine wall-clock fps
// depends on the neighbours; frames per CPU-second is what one dedicated core would give.
double processCpuSeconds() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

const char* kCloneUsage =
    "usage: facecloner clone <video|image-folder|camera[:N]> --out DIR [--rig rig.json]\n"
    "                        [--anim anim.json] [--meshes obj|ply|none] [--posed]\n"
    "                        [--tracker chm|features] [--no-smoothing] [--gain G] [--mirror]\n"
    "                        [--calibration N] [--min-cutoff HZ] [--beta B]\n\n"
    "Track the face (head pose + the 12 feature points and 4 eyelid points), compute the\n"
    "animation parameters dv (paper eq. 13-16: head pose removed, in inter-ocular distances),\n"
    "smooth them (One-Euro filter) and deform the rig's avatar with them. Writes\n"
    "  DIR/anim.json (or --anim)  per frame: status, pose, dv per feature, confidence, timings\n"
    "  DIR/anim.csv               the same, one row per frame\n"
    "  DIR/meshes/frame_NNNNN.obj the deformed avatar (--meshes obj|ply; none by default);\n"
    "                             --posed applies the head's rigid motion to it too.\n"
    "Without --rig the built-in avatar is rigged on the fly (constant width rule, sigma 20).\n"
    "The first --calibration frames (default 10) are taken as the neutral face.\n";

const char* kBenchUsage =
    "usage: facecloner bench [--frames N] [--big-rig-levels L] [--accuracy] [--tracker chm|features]\n\n"
    "Render a 640x480 synthetic sequence of the default avatar (head motion + expressions),\n"
    "then run the whole cloning pipeline on it (pose + features + parameters + deformation) and\n"
    "print JSON figures: fps, per-stage ms, capture-to-output latency; deformation time of a\n"
    "Loop-subdivided rig (L levels, default 4: ~113k vertices). --accuracy adds the ground-\n"
    "truth measurements (dv error in % IOD, cross-talk during pure rotation). Needs the VTK\n"
    "renderer and an X display (xvfb-run -a facecloner bench).\n";

// The built-in avatar rigged with the constant width rule: the default (Mahalanobis-length)
// widths overshoot on this 16-point face (a 7 mm brow raise moved vertices by metres in our
// measurement, docs/cloning.md), the constant σ = 20 mm does not.
std::pair<Rig, AvatarMesh> defaultRig() {
  const fs::path path = builtinAvatarPath();
  AvatarMesh mesh = loadAvatarMesh(path);
  Rig rig = makeRig(mesh, path.string(), seedCorrespondences(mesh.vertexCount(), landmarksPathFor(path)),
                    WidthRule::Constant);
  return {rig, mesh};
}

std::unique_ptr<FrameSource> openSource(const std::string& spec) {
  if (spec == "camera" || spec.rfind("camera:", 0) == 0)
    return std::make_unique<CameraSource>(spec == "camera" ? 0 : std::stoi(spec.substr(7)));
  if (fs::is_directory(spec)) return std::make_unique<ImageSequenceSource>(spec);
  return std::make_unique<VideoFileSource>(spec);
}

void progress(int done, int total) {
  if (!::isatty(STDERR_FILENO)) return;
  const int width = 40;
  const int fill = total > 0 ? std::min(width, done * width / total) : (done % width);
  std::fprintf(stderr, "\r[%s%s] %d/%s", std::string(size_t(fill), '#').c_str(),
               std::string(size_t(width - fill), ' ').c_str(), done, total > 0 ? std::to_string(total).c_str() : "?");
  std::fflush(stderr);
}

struct Figures {
  std::vector<double> capture, pose, features, parameters, deform, latency;
  void add(const StageTimings& t) {
    capture.push_back(t.captureMs);
    pose.push_back(t.poseMs);
    features.push_back(t.featuresMs);
    parameters.push_back(t.parametersMs);
    deform.push_back(t.deformMs);
    latency.push_back(t.latencyMs);
  }
  static double mean(const std::vector<double>& v) {
    return v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
  }
  static double pct(std::vector<double> v, double q) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[size_t(q * double(v.size() - 1))];
  }
  nlohmann::json json() const {
    return {{"capture_ms", mean(capture)},       {"pose_ms", mean(pose)},
            {"features_ms", mean(features)},     {"parameters_ms", mean(parameters)},
            {"deformation_ms", mean(deform)},    {"latency_ms_mean", mean(latency)},
            {"latency_ms_p95", pct(latency, 0.95)}, {"latency_ms_max", pct(latency, 1.0)}};
  }
};

int runClone(const std::vector<std::string>& argv) {
  Args a(argv,
         {"--out", "--rig", "--anim", "--meshes", "--tracker", "--gain", "--calibration", "--min-cutoff", "--beta"},
         {"--no-smoothing", "--mirror", "--posed"});
  if (a.positional().size() != 1) throw UsageError("expected one video, image folder or camera[:N]");
  const auto out = a.value("--out");
  if (!out) throw UsageError("--out DIR is required");
  const std::string meshes = a.valueOr("--meshes", "none");
  if (meshes != "obj" && meshes != "ply" && meshes != "none") throw UsageError("--meshes must be obj, ply or none");
  const std::string tracker = a.valueOr("--tracker", "chm");
  if (tracker != "chm" && tracker != "features") throw UsageError("--tracker must be chm or features");

  auto [rig, mesh] = defaultRig();
  std::string rigName = "built-in astronaut_face (constant widths)";
  if (auto rp = a.value("--rig")) {
    rig = readRig(*rp);
    mesh = loadRigMesh(rig, *rp);
    rigName = *rp;
  }
  fs::create_directories(*out);
  if (meshes != "none") fs::create_directories(fs::path(*out) / "meshes");

  auto source = openSource(a.positional()[0]);
  const std::string sourceName = source->describe();
  const int total = source->frameCount();
  PipelineOptions po;
  po.analyser.calibrationFrames = int(a.number("--calibration", 10));
  auto retargeter = std::make_shared<Retargeter>(rig, mesh);
  ClonePipeline pipeline(std::move(source), retargeter, namedTracker(tracker), detectorInitialiser(), po,
                         std::make_shared<FaceShapePrior>(defaultFaceShapePrior()));
  CloneSettings s;
  s.smoothing = !a.has("--no-smoothing");
  s.filter.minCutoffHz = a.number("--min-cutoff", s.filter.minCutoffHz);
  s.filter.beta = a.number("--beta", s.filter.beta);
  s.retarget.gain = a.number("--gain", 1);
  s.retarget.mirror = a.has("--mirror");
  pipeline.setSettings(s);

  const fs::path animPath = a.valueOr("--anim", (fs::path(*out) / "anim.json").string());
  CloneRecorder rec(animPath, fs::path(*out) / "anim.csv",
                    {{"source", sourceName}, {"rig", rigName}, {"tracker", tracker}, {"smoothing", s.smoothing},
                     {"one_euro", {{"min_cutoff_hz", s.filter.minCutoffHz}, {"beta", s.filter.beta},
                                   {"derivative_cutoff_hz", s.filter.derivativeCutoffHz}}}});
  Figures fig;
  std::map<std::string, int> statusCount;
  int n = 0;
  const auto t0 = Clock::now();
  pipeline.start();
  AvatarMesh outMesh = mesh;
  while (auto f = pipeline.next(std::chrono::milliseconds(60000))) {
    rec.add(*f);
    fig.add(f->timing);
    ++statusCount[toString(f->status)];
    if (meshes != "none") {
      Positions p = f->positions.cast<double>();
      if (a.has("--posed")) p = ((f->avatarTransform.linear() * p.transpose()).colwise() + f->avatarTransform.translation()).transpose();
      outMesh.setPositions(p);
      char name[64];
      std::snprintf(name, sizeof name, "frame_%05d.%s", f->index, meshes.c_str());
      saveAvatarMesh(outMesh, fs::path(*out) / "meshes" / name);
    }
    progress(++n, total);
  }
  if (::isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");
  pipeline.stop();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  if (auto e = pipeline.error()) {
    std::cerr << "facecloner clone: " << *e << "\n";
    return kExitFailure;
  }
  nlohmann::json summary = fig.json();
  summary["frames"] = n;
  summary["fps"] = wall > 0 ? n / wall : 0;
  summary["status_counts"] = statusCount;
  rec.finish(summary);
  std::cout << "source:  " << sourceName << "\nframes:  " << n << " (" << summary["fps"].get<double>() << " fps)\n"
            << "status:  " << nlohmann::json(statusCount).dump() << "\n"
            << "written: " << animPath.string() << ", " << (fs::path(*out) / "anim.csv").string()
            << (meshes != "none" ? ", meshes/" : "") << "\n";
  return statusCount["tracking"] > 0 ? kExitOk : kExitFailure;
}

#ifdef FC_HAVE_RENDER
nlohmann::json evaluationJson(const EvaluationResult& r) {
  return {{"case", r.caseName},
          {"pose", r.poseSource},
          {"frames", r.frames},
          {"measured_frames", r.measuredFrames},
          {"lost_frames", r.lostFrames},
          {"max_rotation_deg", r.maxRotationDeg},
          {"pose_error_deg_mean", r.meanPoseErrorDeg},
          {"dv_error_pct_iod_mean", r.meanErrorPct},
          {"dv_error_pct_iod_p95", r.p95ErrorPct},
          {"dv_error_pct_iod_moving_points_mean", r.meanErrorMovingPct},
          {"cross_talk_pct_iod_mean", r.meanCrossTalkPct},
          {"cross_talk_pct_iod_p95", r.p95CrossTalkPct},
          {"cross_talk_pct_iod_max", r.maxCrossTalkPct}};
}
#endif

int runBench(const std::vector<std::string>& argv) {
  Args a(argv, {"--frames", "--big-rig-levels", "--tracker"}, {"--accuracy"});
#ifndef FC_HAVE_RENDER
  (void)a;
  std::cerr << "facecloner bench: built without the VTK renderer (fc_render)\n";
  return kExitFailure;
#else
  const int frames = int(a.number("--frames", 300));
  const int levels = int(a.number("--big-rig-levels", 4));
  const std::string tracker = a.valueOr("--tracker", "chm");
  auto [rig, mesh] = defaultRig();
  VtkSyntheticRenderer renderer(mesh);
  const SyntheticHead& head = renderer.head();
  const Positions rest = head.restVertices();
  const RbfDeformer deformer(rest, rigBasis(rig, rest), rig.rbf);

  // 640×480 frames: the "expressions under head motion" case, replayed to `frames` frames.
  EvaluationCase c = standardEvaluationCases()[1];
  const ExpressionTimeline timeline(rig, rest, c.expressions);
  SceneOptions scene;
  const ScriptedScene sc(renderer, c.motion, scene);
  std::vector<cv::Mat> images;
  std::vector<HeadPose> poses;
  for (int i = 0; i < sc.frameCount(); ++i) {
    const Positions p = deformer.deform(rigDisplacements(rig, timeline.at(i)));
    SynthFrame f = sc.frame(i, &p);
    images.push_back(f.image);
    poses.push_back(f.pose);
  }
  const int loops = std::max(1, (frames + int(images.size()) - 1) / int(images.size()));

  nlohmann::json out;
  out["frame_size"] = {scene.camera.width, scene.camera.height};
  out["tracker"] = tracker;
  out["hardware_threads"] = std::thread::hardware_concurrency();
  auto runPipeline = [&](std::shared_ptr<const Retargeter> r) {
    PipelineOptions po;
    auto src = std::make_unique<MemoryFrameSource>(images, 30, loops, poses);
    ClonePipeline p(std::move(src), r, namedTracker(tracker), truthInitialiser(head, rig, poses[0], scene.camera), po,
                    std::make_shared<FaceShapePrior>(defaultFaceShapePrior()));
    Figures fig;
    int n = 0, tracking = 0;
    const auto t0 = Clock::now();
    const double cpu0 = processCpuSeconds();
    p.start();
    while (auto f = p.next(std::chrono::milliseconds(60000))) {
      fig.add(f->timing);
      ++n;
      tracking += f->status == CloneStatus::Tracking;
    }
    p.stop();
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    const double cpu = processCpuSeconds() - cpu0;
    nlohmann::json j = fig.json();
    j["frames"] = n;
    j["frames_tracking"] = tracking;
    j["fps"] = n / wall;
    // All threads' CPU time (capture, analysis, deformation, queues): the one-core figure.
    j["cpu_ms_per_frame"] = 1000.0 * cpu / std::max(1, n);
    j["fps_per_cpu_core"] = cpu > 0 ? n / cpu : 0;
    j["vertices"] = r->vertexCount();
    return j;
  };
  out["pipeline_default_rig"] = runPipeline(std::make_shared<Retargeter>(rig, mesh));

  // Deformation of a large rig: the default avatar Loop-subdivided (original vertices keep
  // their indices, so the correspondences carry over).
  const AvatarMesh big = loopSubdivide(mesh, levels);
  Rig bigRig = makeRig(big, "subdivided", rig.correspondences, WidthRule::Constant);
  auto bigR = std::make_shared<Retargeter>(bigRig, big);
  {
    FeatureDisplacementsF d = bigR->centreDisplacements(knownExpression("smile", rig, rest) / bigR->interOcular(), {});
    PositionsF pos;
    const int reps = 50;
    const auto t0 = Clock::now();
    for (int i = 0; i < reps; ++i) bigR->deform(d, pos);
    out["deformation_big_rig"] = {
        {"vertices", big.vertexCount()},
        {"ms_per_frame", std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / reps}};
  }
  out["pipeline_big_rig"] = runPipeline(bigR);

  if (a.has("--accuracy")) {
    nlohmann::json acc = nlohmann::json::array();
    for (const auto& ec : standardEvaluationCases())
      for (bool truth : {true, false}) {
        EvaluationOptions eo;
        eo.poseFromTruth = truth;
        eo.tracker = tracker;
        acc.push_back(evaluationJson(evaluateCloning(renderer, rig, ec, eo)));
      }
    out["accuracy"] = acc;
  }
  std::cout << out.dump(2) << "\n";
  return kExitOk;
#endif
}

RegisterCommand regClone{{"clone", "clone facial expressions from a video onto a rigged avatar", kCloneUsage, runClone}};
RegisterCommand regBench{{"bench", "benchmark the cloning pipeline on a synthetic sequence (JSON figures)", kBenchUsage,
                          runBench}};

}  // namespace
}  // namespace fc::cli
