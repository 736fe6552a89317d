// `facecloner evaluate-pose`: head pose over the face population (issue 16). Every chosen
// motion on every chosen face, in both renderers and at both resolutions, tracked as
// `facecloner track` tracks; prints one row per run and the population table (mean over the
// faces and the worst face, per case), optionally all rows as CSV.
#include "app/cli/args.h"
#include "app/cli/command.h"
#include "core/clone/face_shape_model.h"
#include "core/clone/rendered_pose_evaluation.h"
#include "core/rig/seed_correspondences.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/synth/face_population.h"
#include "core/synth/face_variation.h"
#include "core/synth/population_scene.h"
#include "core/synth/raster_synthetic_renderer.h"
#include "core/track/face_relief.h"
#include "core/track/landmark_pose.h"
#ifdef FC_HAVE_RENDER
#include "ui/render/vtk_synthetic_renderer.h"
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <unistd.h>

namespace fc::cli {
namespace {

const char* kUsage =
    "usage: facecloner evaluate-pose [--population DIR] [--split test|train|all] [--faces ID,...]\n"
    "                                [--renderers vtk,raster] [--sizes 640x480,1280x720]\n"
    "                                [--motions all|NAME,...] [--methods chm,features]\n"
    "                                [--variations none|all|NAME,...] [--frames N] [--noise SIGMA]\n"
    "                                [--face-width MM] [--csv FILE]\n\n"
    "Head pose on the face population (tests/data/population: real people's faces, split by\n"
    "person into training and test faces). For every face, renderer, image size and motion the\n"
    "face is rendered under the scripted motion (lighting direction and background vary with\n"
    "the face), tracked as `facecloner track` tracks (face detector + feature points on frame 0,\n"
    "re-detection after a loss), and compared with the truth. Prints a row per run, then per\n"
    "case the population's mean rotation error and its worst face, and the silent failures\n"
    "(frames reported tracked with more than 10° of error).\n\n"
    "  --split       faces to run (default test: parameters are chosen on train, measured on test)\n"
    "  --faces       only these faces of the split, each in the scene (light, background, noise)\n"
    "                the whole split's run gives it, with the same --motions list\n"
    "  --renderers   vtk (VTK, needs an X display) and/or raster (core's software renderer);\n"
    "                default both when built with VTK\n"
    "  --sizes       default 640x480 (focal 640) and 1280x720 (focal 1000: not the image width)\n"
    "  --motions     default all built-in motions (facecloner synth --help lists them)\n"
    "  --variations  controlled variations of each face (core/synth/face_variation.h):\n"
    "                none (default), all, or names such as wide,glasses\n"
    "  --frames      resample every motion to N frames (quick runs)\n"
    "  --noise       camera noise σ in grey levels added to every frame (default 2)\n"
    "  --face-width  the tracker's assumed face width in mm (default 150, as a user's)\n"
    "  --csv         also write every run as a CSV row\n"
    "  --per-frame FILE        every frame of every run: error, status, the check's disagreement\n"
    "  --no-landmark-check     track without checking the pose against the landmark network\n"
    "  --max-disagreement DEG  the check's threshold (LandmarkCheck::maxDisagreementDeg)\n"
    "  --disagreement-slope K  the check's growth with the turn (disagreementPerTurnDeg)\n"
    "  --check-every N         the check's cadence in frames\n"
    "  --landmark-pose-error   with --per-frame: also the landmark pose's own error on every frame\n"
    "  --write-landmark-model FILE  write the landmark pose model (core/track/landmark_pose.h):\n"
    "                the mean of the selected faces, which must be the training split; no evaluation\n"
    "  --shading-basis N       the registration's shading field: 0 none, 3 {1,nx,ny}, 4 {1,nx,ny,nz}\n"
    "  --high-pass-share S     register on a high-passed image, σ = S × the face's width (0 = off)\n"
    "  --key-frame-doubt Q     hold the template on frames the key frame matches below Q (0 = off)\n"
    "  --unrecognised-below Q  a frame the key frame matches below Q confirms no pose, is lost when\n"
    "                          the check finds no face, and is checked with the flat margin (default 0.7, 0 = off)\n"
    "  --recover-template-jump DEG  recoveries further than DEG need the key frame (default 20, 0 = off)\n"
    "  --no-recovery-reregistration  take a recovered pose as the recovery found it, not re-registered\n"
    "                          against its nearest key frame (ChmOptions::reregisterRecovery)\n"
    "  --recovery-passes N     at most N re-registrations of a recovery (ChmOptions::recoveryReregistrationPasses)\n"
    "  --suspect-slope K       the check's margin per degree of turn on suspect frames (< 0: as any frame)\n"
    "  --no-face-relief        track with the bare cylinder instead of the mean face's relief on it\n"
    "  --write-face-relief FILE  write the face relief (core/track/face_relief.h): the mean of the\n"
    "                selected faces, which must be the training split; no evaluation\n"
    "  --write-face-shape-model FILE  write the cloning's face shape model (core/clone/face_shape_model.h):\n"
    "                the mean and main modes of the selected faces, which must be the training split\n";

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

cv::Size parseSize(const std::string& s) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 64 || h < 64)
    throw UsageError("--sizes expects WxH values (e.g. 640x480), got '" + s + "'");
  return {w, h};
}

// The resolutions: 640×480 with the default focal length, 1280×720 with one that is
// not the image width (a wider lens, as webcams have).
double focalFor(cv::Size s) { return s.width == 1280 && s.height == 720 ? 1000.0 : 0.0; }

struct Row {
  std::string face, variation, renderer, size, motion, method;
  PoseRunResult r;
};

std::unique_ptr<SyntheticRenderer> makeRenderer(const std::string& kind, const AvatarMesh& mesh) {
  if (kind == "raster") return std::make_unique<RasterSyntheticRenderer>(mesh);
#ifdef FC_HAVE_RENDER
  if (kind == "vtk") return std::make_unique<VtkSyntheticRenderer>(mesh);
#endif
  throw UsageError("unknown or unavailable renderer '" + kind + "'");
}

int runEvaluatePose(const std::vector<std::string>& argv) {
  Args args(argv, {"--population", "--split", "--faces", "--renderers", "--sizes", "--motions", "--methods",
                   "--variations", "--frames", "--noise", "--face-width", "--csv", "--per-frame", "--max-disagreement", "--disagreement-slope", "--write-landmark-model",
                   "--write-face-relief", "--write-face-shape-model", "--check-every", "--shading-basis", "--high-pass-share", "--key-frame-doubt", "--suspect-slope",
                   "--unrecognised-below", "--recover-template-jump", "--recovery-passes"},
            {"--no-landmark-check", "--landmark-pose-error", "--no-face-relief", "--no-recovery-reregistration"});
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  const std::filesystem::path dir = args.value("--population") ? std::filesystem::path(*args.value("--population"))
                                                               : defaultPopulationDir();
  if (dir.empty()) throw UsageError("no face population found: give --population DIR");
  std::vector<PopulationFace> faces;
  try {
    faces = populationSplit(readPopulation(dir), args.valueOr("--split", "test"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  // A face's scene (light, background, noise seed) follows its place in the split, so that
  // `--faces ID` re-runs exactly what the whole split's run gave that face.
  std::vector<size_t> splitIndex(faces.size());
  for (size_t i = 0; i < faces.size(); ++i) splitIndex[i] = i;
  if (const auto only = args.value("--faces")) {
    const auto ids = splitList(*only);
    std::vector<PopulationFace> kept;
    std::vector<size_t> keptIndex;
    for (size_t i = 0; i < faces.size(); ++i)
      if (std::find(ids.begin(), ids.end(), faces[i].id) != ids.end()) kept.push_back(faces[i]), keptIndex.push_back(i);
    faces = std::move(kept);
    splitIndex = std::move(keptIndex);
  }
  if (faces.empty()) throw UsageError("no faces selected");
  if (const auto reliefFile = args.value("--write-face-relief")) {
    // Like the landmark model, a parameter of the tracker: from training faces only.
    if (args.valueOr("--split", "test") != "train") throw UsageError("--write-face-relief needs --split train");
    std::vector<AvatarMesh> meshes;
    for (const auto& f : faces) meshes.push_back(loadAvatarMesh(f.mesh));
    writeMeanFace(*reliefFile, buildMeanFace(meshes));
    std::printf("wrote the mean face of %zu training faces (the face relief) to %s\n", meshes.size(), reliefFile->c_str());
    return kExitOk;
  }
  if (const auto shapeFile = args.value("--write-face-shape-model")) {
    // The stabilised frame's face prior (issue 17): from training faces only.
    if (args.valueOr("--split", "test") != "train") throw UsageError("--write-face-shape-model needs --split train");
    std::vector<FaceShapePrior> shapes;
    for (const auto& f : faces) shapes.push_back(loadFaceShapePrior(f.mesh, landmarksPathFor(f.mesh)));
    const FaceShapeModel model = buildFaceShapeModel(shapes);
    writeFaceShapeModel(*shapeFile, model);
    std::printf("wrote the face shape model (mean + %zu modes) of %zu training faces to %s\n", model.modes.size(),
                shapes.size(), shapeFile->c_str());
    return kExitOk;
  }
  if (const auto modelFile = args.value("--write-landmark-model")) {
    // The model is a parameter of the tracker: it may only come from training faces.
    if (args.valueOr("--split", "test") != "train") throw UsageError("--write-landmark-model needs --split train");
    std::vector<Positions> shapes;
    for (const auto& f : faces) shapes.push_back(loadAvatarMesh(f.mesh).positions());
    writeLandmarkPoseModel(*modelFile, buildLandmarkPoseModel(shapes));
    std::printf("wrote the landmark pose model of %zu training faces to %s\n", shapes.size(), modelFile->c_str());
    return kExitOk;
  }
#ifdef FC_HAVE_RENDER
  const std::string defaultRenderers = "vtk,raster";
#else
  const std::string defaultRenderers = "raster";
#endif
  const auto renderers = splitList(args.valueOr("--renderers", defaultRenderers));
  std::vector<cv::Size> sizes;
  for (const auto& s : splitList(args.valueOr("--sizes", "640x480,1280x720"))) sizes.push_back(parseSize(s));
  std::vector<std::string> motions = splitList(args.valueOr("--motions", "all"));
  if (motions == std::vector<std::string>{"all"}) motions = MotionScript::builtinNames();
  const auto methods = splitList(args.valueOr("--methods", "chm"));
  std::vector<FaceVariation> variations;
  const std::string varArg = args.valueOr("--variations", "none");
  try {
    if (varArg == "all") variations = standardFaceVariations();
    else
      for (const auto& v : splitList(varArg)) variations.push_back(faceVariation(v));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const double frames = args.number("--frames", 0);
  PoseRunOptions opt;
  opt.sensorNoiseGrey = args.number("--noise", 2);
  opt.faceWidthMm = args.number("--face-width", 150);
  opt.landmarkCheck = !args.has("--no-landmark-check");
  opt.faceRelief = !args.has("--no-face-relief");
  opt.landmarkPoseError = args.has("--landmark-pose-error");
  opt.maxDisagreementDeg = args.number("--max-disagreement", -1);
  opt.disagreementPerTurnDeg = args.number("--disagreement-slope", -1);
  opt.checkEveryFrames = int(args.number("--check-every", 0));
  opt.shadingBasis = int(args.number("--shading-basis", -1));
  opt.highPassFaceShare = args.number("--high-pass-share", -1);
  opt.keyFrameDoubtBelow = args.number("--key-frame-doubt", -1);
  opt.unrecognisedBelow = args.number("--unrecognised-below", -1);
  opt.recoverFromTemplateMaxJumpDeg = args.number("--recover-template-jump", -1);
  opt.reregisterRecovery = !args.has("--no-recovery-reregistration");
  opt.recoveryReregistrationPasses = int(args.number("--recovery-passes", -1));
  opt.suspectPerTurnDeg = args.number("--suspect-slope", -2);
  if (frames < 0 || opt.sensorNoiseGrey < 0 || opt.faceWidthMm <= 0)
    throw UsageError("--frames, --noise and --face-width must be positive");

  const auto work = std::filesystem::temp_directory_path() / ("facecloner-evaluate-pose-" + std::to_string(::getpid()));
  std::vector<Row> rows;
  std::printf("| face | variation | renderer | size | motion | method | rot. mean | p95 | max | lost | to recover | "
              "tracked > 10° | lost while ≥ 70 %% hidden | track ms |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (size_t fi = 0; fi < faces.size(); ++fi) {
    const AvatarMesh base = loadAvatarMesh(faces[fi].mesh);
    for (const FaceVariation& var : variations) {
      const AvatarMesh mesh = var.name == "none" ? base : applyFaceVariation(base, var, work);
      for (const std::string& rk : renderers) {
        std::unique_ptr<SyntheticRenderer> renderer = makeRenderer(rk, mesh);
        for (const cv::Size size : sizes) {
          for (size_t mi = 0; mi < motions.size(); ++mi) {
            MotionScript script;
            try {
              script = MotionScript::fromNameOrFile(motions[mi]);
            } catch (const MotionScriptError& e) {
              throw UsageError(e.what());
            }
            if (frames >= 2) script = script.resampled(int(frames));
            // Lighting and noise vary with the face, so no face sees only one room.
            const PopulationScene room = populationScene(
                script, splitIndex[fi], mi, PinholeCamera::forImage(size.width, size.height, focalFor(size)));
            script = room.script;
            const ScriptedScene scripted(*renderer, room.script, room.scene, room.seed);
            for (const std::string& method : methods) {
              opt.method = method;
              Row row{faces[fi].id, var.name, rk, std::to_string(size.width) + "x" + std::to_string(size.height),
                      script.name(), method, runRenderedPoseCase(scripted, opt)};
              const PoseRunResult& r = row.r;
              const std::string recover = r.framesToRecover == -2 ? "–" : r.framesToRecover < 0 ? "never"
                                                                                                : std::to_string(r.framesToRecover);
              const std::string heavy = r.heavyOccludedFrames ? std::to_string(r.heavyOccludedLost) + "/" +
                                                                    std::to_string(r.heavyOccludedFrames)
                                                              : "–";
              std::printf("| %s | %s | %s | %s | %s | %s | %.2f | %.2f | %.2f | %d | %s | %d | %s | %.2f |\n",
                          row.face.c_str(), row.variation.c_str(), rk.c_str(), row.size.c_str(), row.motion.c_str(),
                          method.c_str(), r.stats.meanRotation, r.p95Rotation, r.stats.maxRotation, r.stats.lostFrames,
                          recover.c_str(), r.silentFailures, heavy.c_str(), r.trackMsPerFrame);
              std::fflush(stdout);
              rows.push_back(std::move(row));
            }
          }
        }
      }
    }
  }
  std::error_code ec;
  std::filesystem::remove_all(work, ec);

  // The population table: per case, the mean over faces and the worst face.
  struct Agg {
    double sum = 0, p95 = 0, worst = -1;
    std::string worstFace;
    int n = 0, silent = 0, lost = 0, heavy = 0, heavyLost = 0, maxRecover = -2;
    bool neverRecovered = false;
  };
  std::map<std::string, Agg> byCase;
  std::map<std::string, Agg> byMethod;
  std::vector<std::string> order;
  for (const Row& row : rows) {
    const std::string key = row.method + " | " + row.renderer + " | " + row.size + " | " + row.motion;
    if (!byCase.count(key)) order.push_back(key);
    const std::string who = row.face + (row.variation == "none" ? "" : "/" + row.variation);
    for (Agg* a : {&byCase[key], &byMethod[row.method]}) {
      a->sum += row.r.stats.meanRotation;
      a->p95 += row.r.p95Rotation;
      ++a->n;
      a->silent += row.r.silentFailures;
      a->lost += row.r.stats.lostFrames;
      a->heavy += row.r.heavyOccludedFrames;
      a->heavyLost += row.r.heavyOccludedLost;
      if (row.r.framesToRecover == -1) a->neverRecovered = true;
      a->maxRecover = std::max(a->maxRecover, row.r.framesToRecover);
      if (row.r.stats.meanRotation > a->worst) a->worst = row.r.stats.meanRotation, a->worstFace = who;
    }
  }
  std::printf("\n| method | renderer | size | motion | faces | rot. mean (population) | p95 (mean) | worst face | "
              "tracked > 10° | lost frames | lost while ≥ 70 %% hidden | to recover (max) |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& key : order) {
    const Agg& a = byCase[key];
    const std::string recover = a.neverRecovered ? "never" : a.maxRecover == -2 ? "–" : std::to_string(a.maxRecover);
    const std::string heavy = a.heavy ? std::to_string(a.heavyLost) + "/" + std::to_string(a.heavy) : "–";
    std::printf("| %s | %d | %.2f | %.2f | %s %.2f | %d | %d | %s | %s |\n", key.c_str(), a.n, a.sum / a.n, a.p95 / a.n,
                a.worstFace.c_str(), a.worst, a.silent, a.lost, heavy.c_str(), recover.c_str());
  }
  for (const auto& [method, a] : byMethod)
    std::printf("\n%s over all %d runs: mean rotation error %.2f°, worst run %s %.2f°, %d frames tracked > 10°\n",
                method.c_str(), a.n, a.sum / a.n, a.worstFace.c_str(), a.worst, a.silent);

  if (const auto file = args.value("--per-frame")) {
    std::ofstream out(*file);
    if (!out) throw std::runtime_error("cannot write '" + *file + "'");
    out << "face,variation,renderer,size,motion,method,frame,rotation_error,status,disagreement,occluded,"
           "yaw,pitch,roll,true_yaw,true_pitch,true_roll,landmark_pose_error,landmark_pose_angle,quality,key_frame_quality,"
           "from_verified,judged_occluded\n";
    for (const Row& row : rows)
      for (size_t k = 0; k < row.r.status.size(); ++k)
        out << row.face << ',' << row.variation << ',' << row.renderer << ',' << row.size << ',' << row.motion << ','
            << row.method << ',' << k << ',' << row.r.rotationError[k] << ',' << row.r.status[k] << ','
            << row.r.disagreement[k] << ',' << row.r.occludedFraction[k] << ',' << row.r.estimated[k].yaw << ','
            << row.r.estimated[k].pitch << ',' << row.r.estimated[k].roll << ',' << row.r.truth[k].yaw << ','
            << row.r.truth[k].pitch << ',' << row.r.truth[k].roll << ','
            << (k < row.r.landmarkPoseError.size() ? row.r.landmarkPoseError[k] : std::nan("")) << ','
            << (k < row.r.landmarkPoseAngle.size() ? row.r.landmarkPoseAngle[k] : std::nan("")) << ','
            << row.r.quality[k] << ',' << row.r.keyFrameQuality[k] << ',' << row.r.fromVerifiedDeg[k] << ','
            << int(row.r.judgedOccluded[k]) << '\n';
  }
  if (const auto csv = args.value("--csv")) {
    std::ofstream out(*csv);
    if (!out) throw std::runtime_error("cannot write '" + *csv + "'");
    out << "face,variation,renderer,size,motion,method,mean_rot,p95_rot,max_rot,mean_yaw,mean_pitch,mean_roll,"
           "final_rot,lost,to_recover,silent_failures,heavy_occluded,heavy_occluded_lost,track_ms,"
           "max_disagreement_under_5deg,min_disagreement_over_10deg\n";
    for (const Row& row : rows) {
      const PoseRunResult& r = row.r;
      out << row.face << ',' << row.variation << ',' << row.renderer << ',' << row.size << ',' << row.motion << ','
          << row.method << ',' << r.stats.meanRotation << ',' << r.p95Rotation << ',' << r.stats.maxRotation << ','
          << r.stats.meanYaw << ',' << r.stats.meanPitch << ',' << r.stats.meanRoll << ',' << r.stats.finalRotation << ','
          << r.stats.lostFrames << ',' << r.framesToRecover << ',' << r.silentFailures << ',' << r.heavyOccludedFrames
          << ',' << r.heavyOccludedLost << ',' << r.trackMsPerFrame;
      // The landmark check's margins: its largest value on frames that were right, its smallest
      // on frames that were wrong (for choosing maxDisagreement on training faces).
      double okMax = 0, badMin = 1e9;
      for (size_t k = 0; k < r.disagreement.size(); ++k) {
        if (!std::isfinite(r.disagreement[k]) || r.occludedFraction[k] > 0) continue;
        if (r.rotationError[k] < 5) okMax = std::max(okMax, r.disagreement[k]);
        if (r.rotationError[k] > 10) badMin = std::min(badMin, r.disagreement[k]);
      }
      out << ',' << okMax << ',' << (badMin < 1e9 ? badMin : -1) << '\n';
    }
  }
  return kExitOk;
}

RegisterCommand reg{{"evaluate-pose", "head pose over the face population (train/test split, both renderers)",
                     kUsage, runEvaluatePose}};

}  // namespace
}  // namespace fc::cli
