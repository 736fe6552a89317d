// `facecloner clone`: run the cloning pipeline (core/clone) on a video, an image folder or a
// camera and write per-frame pose + δv (JSON and CSV) and optionally the deformed meshes.
// `facecloner bench`: the whole pipeline on a rendered synthetic sequence, figures as JSON
// (and the ground-truth accuracy with --accuracy). Both commands live here because files
// named cmd_<module>.cpp are compiled only when that module is built.
#include "app/cli/args.h"
#include "app/cli/command.h"
#include "core/clone/clone_evaluation.h"
#include "core/clone/atomic_write.h"
#include "core/clone/clone_pipeline.h"
#include "core/clone/clone_progress.h"
#include "core/clone/input_fingerprint.h"
#include "core/clone/clone_recorder.h"
#include "core/clone/image_sequence_source.h"
#include "core/clone/soak.h"
#include "core/clone/population_soak.h"
#include "core/clone/video_frame_source.h"
#ifdef FC_HAVE_EXPORT
#include "core/export/vmc_stream.h"
#endif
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
#include <fstream>
#include <iostream>
#include <ctime>
#include <numeric>
#include <sstream>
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
    "usage: facecloner clone <video|image-folder|camera[:N]> --out DIR [--rig rig.json] [--resume]\n"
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
    "The first --calibration frames (default 10) are taken as the neutral face.\n\n"
    "Interrupted runs: each mesh is written atomically and DIR/progress.json counts the frames\n"
    "on disk; anim.json and anim.csv appear only when the run ends (anim.csv.partial until then).\n"
    "  --resume        carry on an interrupted run in DIR (same source and options): the frames\n"
    "                  already written are re-analysed but not rewritten, so the result equals\n"
    "                  an uninterrupted run's.\n"
    "  --stop-after N  stop after N frames as if interrupted (for testing --resume).\n"
    "A source that fails part-way (truncated video, camera gone) ends the run with an error;\n"
    "the frames before it are written and anim.json's summary names the error.\n\n"
    "Live streaming (VMC protocol, OSC over UDP: VSeeFace, Warudo, VNyan, EVMC4U):\n"
    "  --vmc HOST:PORT  send every frame's head rotation and ARKit blendshape weights there\n"
    "                   (default port 39539); never slows the run: a frame the network\n"
    "                   cannot take in time is dropped from the stream, not from the run.\n"
    "  --vmc-names arkit|vrm  ARKit's 52 names (default; 'perfect sync') or VRM 0 presets\n"
    "  --vmc-no-bundle  one UDP packet per message, for receivers that cannot take bundles\n"
    "The ARKit weights use the calibration beside the rig (facecloner export calibrate).\n";

const char* kBenchUsage =
    "usage: facecloner bench [--frames N] [--repeats R] [--big-rig-levels L] [--accuracy]\n"
    "                        [--tracker chm|features] [--no-landmark-fusion] [--no-landmark-check]\n"
    "                        [--vmc HOST:PORT]\n\n"
    "Render a 640x480 synthetic sequence of the default avatar (head motion + expressions),\n"
    "then run the whole cloning pipeline on it (pose + features + parameters + deformation) and\n"
    "print JSON figures: fps, per-stage ms, capture-to-output latency; deformation time of a\n"
    "Loop-subdivided rig (L levels, default 4: ~113k vertices). --accuracy adds the ground-\n"
    "truth measurements (dv error in % IOD, cross-talk during pure rotation). --repeats R runs\n"
    "each pipeline R times (default 1) and adds the least CPU time per frame of the R runs\n"
    "(best_cpu_ms_per_frame): on a shared machine the neighbours only ever add time. Needs the\n"
    "VTK renderer and an X display (xvfb-run -a facecloner bench). --no-landmark-fusion runs\n"
    "the feature stage with LK alone (AnalyserOptions::fusion off), to see what the landmark\n"
    "network's pass per frame costs; --no-landmark-check runs the head tracker without its\n"
    "landmark check (core/track/landmark_check.h), to see what the check costs. --vmc HOST:PORT\n"
    "runs the default-rig pipeline a second time streaming every frame over VMC (facecloner\n"
    "clone --vmc): pipeline_default_rig_vmc against pipeline_default_rig is what streaming costs.\n";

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

// What makes one run's output differ from another's: a --resume must be given the same.
nlohmann::json outputOptions(const Args& a, const std::string& source, const std::string& meshes,
                             const std::string& tracker, const CloneSettings& s, int calibration) {
  std::error_code ec;
  const fs::path abs = fs::absolute(source, ec);
  return {{"source", ec ? source : abs.lexically_normal().string()},
          {"rig", a.valueOr("--rig", "")},
          {"meshes", meshes},
          {"posed", a.has("--posed")},
          {"tracker", tracker},
          {"smoothing", s.smoothing},
          {"min_cutoff_hz", s.filter.minCutoffHz},
          {"beta", s.filter.beta},
          {"gain", s.retarget.gain},
          {"mirror", s.retarget.mirror},
          {"calibration", calibration}};
}

// The files behind the options, as they are now: a resume also refuses when one of them
// changed (same name, other content), since the frames on disk were made from the old one.
nlohmann::json inputFingerprints(const std::string& source, const std::optional<std::string>& rigPath) {
  nlohmann::json j;
  if (fs::exists(source)) j["source"] = fileFingerprint(source);
  if (rigPath) {
    j["rig"] = fileFingerprint(*rigPath, 0);  // the whole rig: its content is what is resumed
    try {
      j["rig mesh"] = fileFingerprint(resolveRigMeshPath(readRig(*rigPath), *rigPath));
    } catch (const std::exception&) {
      // An unreadable rig fails below with its own message.
    }
  }
  return j;
}

fs::path meshPath(const fs::path& out, int index, const std::string& ext) {
  char name[64];
  std::snprintf(name, sizeof name, "frame_%05d.%s", index, ext.c_str());
  return out / "meshes" / name;
}

// A fresh run owns the files it writes: old frame meshes of an earlier (longer) run in the
// same folder would otherwise mix with the new ones.
void clearPreviousOutput(const fs::path& out) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out / "meshes", ec))
    if (e.path().filename().string().rfind("frame_", 0) == 0) fs::remove(e.path(), ec);
  for (const char* f : {"progress.json", "anim.json", "anim.csv", "anim.csv.partial"}) fs::remove(out / f, ec);
}

int runClone(const std::vector<std::string>& argv) {
  Args a(argv,
         {"--out", "--rig", "--anim", "--meshes", "--tracker", "--gain", "--calibration", "--min-cutoff", "--beta",
          "--stop-after", "--vmc", "--vmc-names"},
         {"--no-smoothing", "--mirror", "--posed", "--resume", "--vmc-no-bundle"});
  if (a.positional().size() != 1) throw UsageError("expected one video, image folder or camera[:N]");
  const auto outArg = a.value("--out");
  if (!outArg) throw UsageError("--out DIR is required");
  const fs::path out = *outArg;
  const std::string meshes = a.valueOr("--meshes", "none");
  if (meshes != "obj" && meshes != "ply" && meshes != "none") throw UsageError("--meshes must be obj, ply or none");
  const std::string tracker = a.valueOr("--tracker", "chm");
  if (tracker != "chm" && tracker != "features") throw UsageError("--tracker must be chm or features");
  const std::string sourceSpec = a.positional()[0];
  const bool resume = a.has("--resume");
  if (resume && sourceSpec.rfind("camera", 0) == 0 && !fs::exists(sourceSpec))
    throw UsageError("--resume needs a video or an image folder: a camera cannot replay what it showed");
  const long stopAfter = long(a.number("--stop-after", -1));

  CloneSettings s;
  s.smoothing = !a.has("--no-smoothing");
  s.filter.minCutoffHz = a.number("--min-cutoff", s.filter.minCutoffHz);
  s.filter.beta = a.number("--beta", s.filter.beta);
  s.retarget.gain = a.number("--gain", 1);
  s.retarget.mirror = a.has("--mirror");
  const int calibration = int(a.number("--calibration", 10));
  const nlohmann::json options = outputOptions(a, sourceSpec, meshes, tracker, s, calibration);
  const nlohmann::json inputs = inputFingerprints(sourceSpec, a.value("--rig"));
#ifdef FC_HAVE_EXPORT
  std::unique_ptr<VmcSender> vmc;
  ArkitCalibration arkit;
  if (auto target = a.value("--vmc")) {
    VmcSettings vs;
    try {
      vs = parseVmcTarget(*target);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    const std::string names = a.valueOr("--vmc-names", "arkit");
    if (names != "arkit" && names != "vrm") throw UsageError("--vmc-names must be arkit or vrm");
    vs.names = names == "vrm" ? VmcShapeNames::VrmPresets : VmcShapeNames::Arkit;
    vs.bundle = !a.has("--vmc-no-bundle");
    if (auto rp = a.value("--rig"); rp && fs::exists(arkitCalibrationPathFor(*rp)))
      arkit = readArkitCalibration(arkitCalibrationPathFor(*rp));
    vmc = std::make_unique<VmcSender>(vs);  // a host that does not resolve fails here, before the run
  }
#else
  if (a.value("--vmc")) throw UsageError("--vmc: built without core/export");
#endif

  // --resume: the manifest says how many frames are already on disk, for which options.
  const fs::path progressPath = out / "progress.json";
  long done = 0;
  if (resume) {
    const auto prev = readCloneProgress(progressPath);
    if (!prev) throw UsageError("--resume: " + progressPath.string() + " does not exist (no run to resume there)");
    if (prev->options != options)
      throw UsageError("--resume: the options differ from the interrupted run's (" + prev->options.dump() +
                       "); give the same ones, or drop --resume to start again");
    // Manifests of earlier builds have no fingerprints: nothing to compare them with.
    if (const std::string changed = firstChangedInput(prev->inputs, inputs); !prev->inputs.is_null() && !changed.empty())
      throw UsageError("--resume: the " + changed + " changed since the interrupted run (size, modification time or " +
                       "content); its frames on disk were made from the old one. Drop --resume to start again");
    if (prev->finished) {
      std::cout << "already complete: " << prev->completeFrames << " frames in " << out.string() << "\n";
      return kExitOk;
    }
    done = prev->completeFrames;
  }

  auto [rig, mesh] = defaultRig();
  std::string rigName = "built-in astronaut_face (constant widths)";
  if (auto rp = a.value("--rig")) {
    rig = readRig(*rp);
    mesh = loadRigMesh(rig, *rp);
    rigName = *rp;
  }
  fs::create_directories(out);
  if (meshes != "none") fs::create_directories(out / "meshes");
  if (!resume) clearPreviousOutput(out);
  // A run killed inside an atomic write leaves its temporary behind; never a frame file.
  removeStaleTemporaries(out);
  if (meshes != "none") removeStaleTemporaries(out / "meshes");

  auto source = openSource(sourceSpec);
  const std::string sourceName = source->describe();
  const int total = source->frameCount();
  PipelineOptions po;
  po.analyser.calibrationFrames = calibration;
  po.analyser.redetector = detectorRedetector();  // a lost face is searched by box only
  auto retargeter = std::make_shared<Retargeter>(rig, mesh);
  ClonePipeline pipeline(std::move(source), retargeter, namedTracker(tracker), detectorInitialiser(), po,
                         std::make_shared<FaceShapePrior>(defaultFaceShapePrior()));
  pipeline.setSettings(s);

  const fs::path animPath = a.valueOr("--anim", (out / "anim.json").string());
  CloneRecorder rec(animPath, out / "anim.csv",
                    {{"source", sourceName}, {"rig", rigName}, {"mesh_hash", rig.mesh.hash}, {"tracker", tracker},
                     {"smoothing", s.smoothing},
                     {"one_euro", {{"min_cutoff_hz", s.filter.minCutoffHz}, {"beta", s.filter.beta},
                                   {"derivative_cutoff_hz", s.filter.derivativeCutoffHz}}}});
  CloneProgress manifest;
  manifest.options = options;
  manifest.inputs = inputs;
  manifest.completeFrames = done;
  if (!resume) writeCloneProgress(progressPath, manifest);
  Figures fig;
  std::map<std::string, int> statusCount;
  long n = 0;
  bool interrupted = false;
  const auto t0 = Clock::now();
  pipeline.start();
  AvatarMesh outMesh = mesh;
  while (auto f = pipeline.next(std::chrono::milliseconds(60000))) {
    rec.add(*f);
#ifdef FC_HAVE_EXPORT
    if (vmc) vmc->post(vmcFrameFrom(*f, arkit));
#endif
    fig.add(f->timing);
    ++statusCount[toString(f->status)];
    // The tracker, filter and calibration state of frame k depends on every frame before it
    // and is not saved, so a resumed run replays the analysis of the frames already written
    // and only skips writing them again: its files equal an uninterrupted run's.
    const bool alreadyWritten = n < done && (meshes == "none" || fs::exists(meshPath(out, f->index, meshes)));
    if (meshes != "none" && !alreadyWritten) {
      Positions p = f->positions.cast<double>();
      if (a.has("--posed")) p = ((f->avatarTransform.linear() * p.transpose()).colwise() + f->avatarTransform.translation()).transpose();
      outMesh.setPositions(p);
      saveAvatarMesh(outMesh, meshPath(out, f->index, meshes));  // atomic: temporary + rename
    }
    ++n;
    if (n > manifest.completeFrames) {
      manifest.completeFrames = n;
      manifest.lastIndex = f->index;
      if (meshes != "none") writeCloneProgress(progressPath, manifest);
    }
    progress(int(n), total);
    if (stopAfter >= 0 && n >= stopAfter) {
      interrupted = true;
      break;
    }
  }
  if (::isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");
  // next() also returns nothing after its 60 s timeout: a source that hangs (a camera that
  // stops delivering) must not be written up as a complete run.
  const bool sourceEnded = pipeline.finished() || pipeline.error().has_value();
  pipeline.stop();
  if (interrupted) {
    // For tests of --resume: as if killed here, only without the kill.
    std::cerr << "facecloner clone: stopped after " << n << " frames (--stop-after); resume with --resume\n";
    return kExitFailure;
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  nlohmann::json summary = fig.json();
  summary["frames"] = n;
  summary["fps"] = wall > 0 ? double(n) / wall : 0;
  summary["status_counts"] = statusCount;
  summary["empty_frames_skipped"] = pipeline.stats().emptyFrames;
  std::optional<std::string> error = pipeline.error();
  if (!error && !sourceEnded) error = "the source gave no frame for 60 s; stopped";
  if (error) summary["error"] = *error;
  // On an error the frames delivered before it are still written out whole: a truncated
  // video gives the animation of its readable part, marked with the error.
  rec.finish(summary);
  manifest.finished = true;
  manifest.error = error.value_or("");
  writeCloneProgress(progressPath, manifest);
  if (error) {
    std::cerr << "facecloner clone: " << *error << " (the " << n << " frames before it were written)\n";
    return kExitFailure;
  }
  std::cout << "source:  " << sourceName << "\nframes:  " << n << " (" << summary["fps"].get<double>() << " fps)\n"
            << "status:  " << nlohmann::json(statusCount).dump() << "\n"
            << "written: " << animPath.string() << ", " << (out / "anim.csv").string()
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
  Args a(argv, {"--frames", "--repeats", "--big-rig-levels", "--tracker", "--vmc"},
         {"--accuracy", "--no-landmark-fusion", "--no-landmark-check"});
#ifndef FC_HAVE_RENDER
  (void)a;
  std::cerr << "facecloner bench: built without the VTK renderer (fc_render)\n";
  return kExitFailure;
#else
  const int frames = int(a.number("--frames", 300));
  const int levels = int(a.number("--big-rig-levels", 4));
  const int repeats = std::max(1, int(a.number("--repeats", 1)));
  const std::string tracker = a.valueOr("--tracker", "chm");
  const bool fusion = !a.has("--no-landmark-fusion");
  const bool landmarkCheck = !a.has("--no-landmark-check");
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
  out["landmark_fusion"] = fusion;
  out["hardware_threads"] = std::thread::hardware_concurrency();
#ifdef FC_HAVE_EXPORT
  std::unique_ptr<VmcSender> streaming;  // set for the --vmc run: each frame is also streamed
#endif
  auto runPipeline = [&](std::shared_ptr<const Retargeter> r) {
    PipelineOptions po;
    po.analyser.fusion.enabled = fusion;
    po.analyser.landmarkCheck = landmarkCheck;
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
#ifdef FC_HAVE_EXPORT
      if (streaming) streaming->post(vmcFrameFrom(*f));
#endif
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
  // Each run on its own; the least CPU time per frame is the figure least disturbed by
  // whatever else the machine runs (other processes only ever add to it).
  auto runRepeated = [&](std::shared_ptr<const Retargeter> r) {
    nlohmann::json j = runPipeline(r);
    if (repeats == 1) return j;
    nlohmann::json runs = nlohmann::json::array({j});
    double best = j["cpu_ms_per_frame"].get<double>();
    for (int k = 1; k < repeats; ++k) {
      runs.push_back(runPipeline(r));
      best = std::min(best, runs.back()["cpu_ms_per_frame"].get<double>());
    }
    j["runs"] = runs;
    j["best_cpu_ms_per_frame"] = best;
    j["best_fps_per_cpu_core"] = best > 0 ? 1000.0 / best : 0;
    return j;
  };
  out["pipeline_default_rig"] = runRepeated(std::make_shared<Retargeter>(rig, mesh));
#ifdef FC_HAVE_EXPORT
  // The same pipeline again, streaming every frame over VMC (to a receiver or to nobody):
  // what streaming costs is the difference of the two runs' CPU time per frame.
  if (auto target = a.value("--vmc")) {
    try {
      streaming = std::make_unique<VmcSender>(parseVmcTarget(*target));
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    out["pipeline_default_rig_vmc"] = runRepeated(std::make_shared<Retargeter>(rig, mesh));
    const VmcStats st = streaming->stats();
    out["vmc"] = {{"target", *target}, {"posted", st.posted}, {"sent", st.sent}, {"dropped", st.dropped},
                  {"errors", st.errors}, {"last_error", st.lastError}};
    streaming.reset();
  }
#endif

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
  out["pipeline_big_rig"] = runRepeated(bigR);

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

const char* kSoakUsage =
    "usage: facecloner soak [--frames N] [--loss-every N] [--loss-frames N] [--recover-within N]\n"
    "                       [--tracker chm|features] [--size WxH] [--json FILE]\n\n"
    "Long run of the whole cloning pipeline (issue 9): the default avatar drawn by the OpenCV\n"
    "renderer under a looping head motion (no display needed), N frames (default 100000),\n"
    "black for --loss-frames (30) every --loss-every (3000) frames. Prints frames, time,\n"
    "resident memory at start / after warm-up / end, losses and recoveries (tracking again\n"
    "within --recover-within frames, default 60). Exit 1 if a loss was not recovered.\n\n"
    "facecloner soak --population [--population-dir DIR] [--split test|train|all] [--frames N]\n"
    "                [--case-frames N] [--loss-every N] [--loss-frames N] [--size WxH] [--json FILE]\n"
    "                [--motions NAME,...] [--recovery-slope K] [--per-frame FILE]\n"
    "The generalised head tracker (CHM + landmark check, detector start) over the population's\n"
    "faces in core's software renderer, motions occluder70, yaw60, shake_fast, combined and\n"
    "lighting resampled to --case-frames (300) each, black frames (--loss-frames 10 every\n"
    "--loss-every 150) and lighting jumps (x0.5 / x1.6 for 20 frames every 100). Prints the frames\n"
    "reported tracked while > 10 degrees wrong (silent failures) and the RSS peak after the first\n"
    "face's 5 cases against the peak over them. Exit 1 on any silent failure or growth above 5 %.\n"
    "--motions replaces the five motions; --recovery-slope sets the landmark check's margin per\n"
    "degree of turn for recoveries (LandmarkCheck::recoveryPerTurnDeg; tuning runs); --per-frame writes\n"
    "every frame's status, rotation error, landmark-check disagreement and occluded share as CSV.\n";

// `soak --population`: the generalised tracker over the population's faces (population_soak.h).
int runPopulationSoakCommand(const Args& a) {
  const std::filesystem::path dir = a.value("--population-dir") ? std::filesystem::path(*a.value("--population-dir"))
                                                                 : defaultPopulationDir();
  if (dir.empty()) throw UsageError("no face population found: give --population-dir DIR");
  std::vector<PopulationFace> faces;
  try {
    faces = populationSplit(readPopulation(dir), a.valueOr("--split", "test"));
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
  if (faces.empty()) throw UsageError("no faces in that split");
  PopulationSoakOptions o;
  o.frames = long(a.number("--frames", double(o.frames)));
  o.caseFrames = int(a.number("--case-frames", o.caseFrames));
  o.lossEvery = int(a.number("--loss-every", 150));
  o.lossFrames = int(a.number("--loss-frames", 10));
  o.recoveryPerTurnDeg = a.number("--recovery-slope", -1);
  o.suspectPerTurnDeg = a.number("--suspect-slope", -2);
  if (auto m = a.value("--motions")) {
    o.motions.clear();
    std::stringstream ss(*m);
    for (std::string name; std::getline(ss, name, ',');)
      if (!name.empty()) o.motions.push_back(name);
    if (o.motions.empty()) throw UsageError("--motions needs at least one motion name");
  }
  if (auto sz = a.value("--size")) {
    if (std::sscanf(sz->c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 64 || o.height < 48)
      throw UsageError("--size must be WxH, at least 64x48");
  }
  if (o.frames <= 0 || o.caseFrames < 2) throw UsageError("--frames and --case-frames must be positive");
  std::ofstream perFrame;
  if (auto path = a.value("--per-frame")) {
    perFrame.open(*path);
    if (!perFrame) throw UsageError("cannot write " + *path);
    perFrame << "case,face,motion,frame,status,rotation_error_deg,disagreement_deg,occluded_fraction,quality,"
                "key_frame_quality,from_verified_deg\n";
    o.onCaseFrames = [&perFrame, caseNo = 0](const PopulationSoakCase& c, const PoseRunResult& res) mutable {
      for (size_t k = 0; k < res.status.size(); ++k)
        perFrame << caseNo << ',' << c.face << ',' << c.motion << ',' << k << ',' << res.status[k] << ','
                 << res.rotationError[k] << ',' << (k < res.disagreement.size() ? res.disagreement[k] : NAN) << ','
                 << (k < res.occludedFraction.size() ? res.occludedFraction[k] : NAN) << ','
                 << (k < res.quality.size() ? res.quality[k] : NAN) << ','
                 << (k < res.keyFrameQuality.size() ? res.keyFrameQuality[k] : NAN) << ','
                 << (k < res.fromVerifiedDeg.size() ? res.fromVerifiedDeg[k] : NAN) << '\n';
      ++caseNo;
    };
  }
  const PopulationSoakReport r = runPopulationSoak(faces, o, [](const PopulationSoakReport& p) {
    const auto& c = p.cases.back();
    std::fprintf(stderr, "soak: %ld frames, %.0f s, RSS %.1f MB; %s %s: lost %d, tracked > 10° %d, black lost %d/%d\n",
                 p.frames, p.seconds, c.rssAfter / 1048576.0, c.face.c_str(), c.motion.c_str(), c.lost, c.silentFailures,
                 c.blackFramesLost, c.blackFrames);
  });
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& c : r.cases)
    cases.push_back({{"face", c.face}, {"motion", c.motion}, {"frames", c.frames}, {"lost", c.lost},
                     {"silent_failures", c.silentFailures}, {"black_frames", c.blackFrames},
                     {"black_frames_lost", c.blackFramesLost}, {"mean_rotation_error_deg", c.meanRotationError},
                     {"rss_after_bytes", c.rssAfter}});
  const nlohmann::json j = {{"frames", r.frames}, {"seconds", r.seconds}, {"lost_frames", r.lost},
                            {"silent_failures", r.silentFailures}, {"black_frames", r.blackFrames},
                            {"black_frames_lost", r.blackFramesLost}, {"rss_start_bytes", r.rssStart},
                            {"rss_after_warmup_bytes", r.rssAfterWarmup}, {"rss_end_bytes", r.rssEnd},
                            {"rss_max_bytes", r.rssMax}, {"rss_warmup_max_bytes", r.rssWarmupMax},
                            {"rss_max_after_warmup_bytes", r.rssMaxAfterWarmup}, {"rss_growth", r.rssGrowth()},
                            {"cases", cases}};
  if (auto path = a.value("--json")) std::ofstream(*path) << j.dump(1) << "\n";
  std::printf("frames %ld in %.0f s (%.1f fps) over %zu cases; lost %ld; tracked while > %.0f° wrong: %ld; "
              "black frames reported lost %ld of %ld; RSS start %.1f MB, end %.1f MB, peak over the first %d cases "
              "%.1f MB, peak after them %.1f MB (%+.1f %%)\n",
              r.frames, r.seconds, r.seconds > 0 ? double(r.frames) / r.seconds : 0.0, r.cases.size(), r.lost,
              o.silentErrorDeg, r.silentFailures, r.blackFramesLost, r.blackFrames, r.rssStart / 1048576.0,
              r.rssEnd / 1048576.0, o.warmupCases, r.rssWarmupMax / 1048576.0, r.rssMaxAfterWarmup / 1048576.0,
              100 * r.rssGrowth());
  return r.silentFailures == 0 && r.rssGrowth() <= 0.05 ? kExitOk : kExitFailure;
}

int runSoakCommand(const std::vector<std::string>& argv) {
  Args a(argv, {"--frames", "--loss-every", "--loss-frames", "--recover-within", "--tracker", "--size", "--json",
                "--population-dir", "--split", "--case-frames", "--motions", "--recovery-slope", "--suspect-slope", "--per-frame"},
         {"--population"});
  if (a.has("--population")) return runPopulationSoakCommand(a);
  SoakOptions o;
  o.frames = long(a.number("--frames", double(o.frames)));
  o.lossEvery = int(a.number("--loss-every", o.lossEvery));
  o.lossFrames = int(a.number("--loss-frames", o.lossFrames));
  o.recoverWithin = int(a.number("--recover-within", o.recoverWithin));
  o.tracker = a.valueOr("--tracker", o.tracker);
  if (o.tracker != "chm" && o.tracker != "features") throw UsageError("--tracker must be chm or features");
  if (auto sz = a.value("--size")) {
    if (std::sscanf(sz->c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 64 || o.height < 48)
      throw UsageError("--size must be WxH, at least 64x48");
  }
  if (o.frames <= 0) throw UsageError("--frames must be positive");
  const SoakReport r = runSoak(o, [](const SoakReport& p) {
    if (p.frames % 10000 == 0)
      std::fprintf(stderr, "soak: %ld frames, %.0f s, RSS %.1f MB\n", p.frames, p.seconds, p.rssMax / 1048576.0);
  });
  nlohmann::json losses = nlohmann::json::array();
  for (const auto& l : r.losses)
    losses.push_back({{"start", l.start}, {"detected", l.detected}, {"recovered_after_frames", l.recoveredAfter}});
  const nlohmann::json j = {{"frames", r.frames},         {"seconds", r.seconds},
                            {"fps", r.seconds > 0 ? double(r.frames) / r.seconds : 0},
                            {"tracking_frames", r.tracking}, {"lost_frames", r.lost},
                            {"rss_start_bytes", r.rssStart}, {"rss_after_warmup_bytes", r.rssAfterWarmup},
                            {"rss_end_bytes", r.rssEnd},     {"rss_max_bytes", r.rssMax},
                            {"losses", r.losses.size()},     {"recoveries", r.recoveries()},
                            {"loss_detail", losses},         {"error", r.error},
                            {"options", {{"loss_every", o.lossEvery}, {"loss_frames", o.lossFrames},
                                         {"recover_within", o.recoverWithin}, {"tracker", o.tracker},
                                         {"size", std::to_string(o.width) + "x" + std::to_string(o.height)}}}};
  if (auto path = a.value("--json")) std::ofstream(*path) << j.dump(1) << "\n";
  std::printf("frames %ld in %.0f s (%.0f fps); RSS start %.1f MB, after %ld frames %.1f MB, end %.1f MB, max %.1f MB; "
              "losses %zu, detected %ld, recovered %d%s%s\n",
              r.frames, r.seconds, r.seconds > 0 ? double(r.frames) / r.seconds : 0.0, r.rssStart / 1048576.0,
              o.warmupFrames, r.rssAfterWarmup / 1048576.0, r.rssEnd / 1048576.0, r.rssMax / 1048576.0,
              r.losses.size(),
              long(std::count_if(r.losses.begin(), r.losses.end(), [](const SoakLoss& l) { return l.detected; })),
              r.recoveries(), r.error.empty() ? "" : "; error: ", r.error.c_str());
  return r.error.empty() && r.recoveries() == int(r.losses.size()) ? kExitOk : kExitFailure;
}

RegisterCommand regSoak{{"soak", "long run of the cloning pipeline with induced face losses (memory, recovery)",
                         kSoakUsage, runSoakCommand}};
RegisterCommand regClone{{"clone", "clone facial expressions from a video onto a rigged avatar", kCloneUsage, runClone}};
RegisterCommand regBench{{"bench", "benchmark the cloning pipeline on a synthetic sequence (JSON figures)", kBenchUsage,
                          runBench}};

}  // namespace
}  // namespace fc::cli
