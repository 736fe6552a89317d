#include "core/clone/clone_evaluation.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/update_rig.h"
#include "core/synth/raster_synthetic_renderer.h"
#include "ui/render/vtk_synthetic_renderer.h"
#include "core/clone/clone_pipeline.h"
#include "core/clone/video_frame_source.h"
#include "core/synth/mouth_cavity.h"
#ifdef FC_HAVE_AUTORIG
#include "core/autorig/auto_place.h"
#endif

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <iostream>
#include <map>
#include <memory>
#include <set>
using namespace fc;
// clone_report side <video> <out-prefix> <frame>...: the source frame beside the cloned
// avatar (rendered with the deformed vertices, turned by the avatar transform), one PNG per
// listed frame, for docs/images/cloning-*.png.
int sideBySide(int argc, char** argv) {
  const auto path = builtinAvatarPath();
  AvatarMesh mesh = loadAvatarMesh(path);
  Rig rig = makeRig(mesh, path.string(), seedCorrespondences(mesh.vertexCount(), landmarksPathFor(path)), WidthRule::Constant);
  VtkSyntheticRenderer renderer(mesh);
  std::set<int> wanted;
  for (int i = 4; i < argc; ++i) wanted.insert(std::atoi(argv[i]));
  ClonePipeline p(std::make_unique<VideoFileSource>(argv[2]), std::make_shared<Retargeter>(rig, mesh),
                  namedTracker("chm"), detectorInitialiser(), {}, std::make_shared<FaceShapePrior>(defaultFaceShapePrior()));
  p.start();
  std::map<std::string, int> counts;
  while (auto f = p.next(std::chrono::milliseconds(60000))) {
    ++counts[toString(f->status)];
    if (!wanted.count(f->index)) continue;
    SceneOptions scene;
    scene.camera = PinholeCamera::forImage(480, 480);
    const Positions def = f->positions.cast<double>();
    // The avatar's pose: frontal at the default distance, turned by the head's relative rotation.
    HeadPose pose = renderer.head().frontalPose(scene.camera);
    const Eigen::Matrix3d F = Eigen::Vector3d(1, -1, -1).asDiagonal();  // mesh frame ↔ head frame
    pose.rotation = Eigen::Quaterniond(Eigen::Matrix3d(F * f->avatarTransform.linear() * F));
    cv::Mat avatar = renderer.render(&def, pose, scene);
    cv::Mat src;
    cv::resize(f->image, src, cv::Size(640, 480), 0, 0, cv::INTER_CUBIC);
    for (const auto& q : f->imagePoints)
      if (std::isfinite(q.x)) cv::circle(src, q * float(640.0 / f->image.cols), 4, cv::Scalar(0, 255, 0), -1);
    cv::putText(src, std::string("frame ") + std::to_string(f->index) + "  " + toString(f->status), {10, 30},
                cv::FONT_HERSHEY_SIMPLEX, 0.8, cv::Scalar(255, 255, 255), 2);
    cv::Mat both;
    cv::hconcat(src, avatar, both);
    cv::imwrite(std::string(argv[3]) + std::to_string(f->index) + ".png", both);
  }
  p.stop();
  for (auto& [k, v] : counts) std::cout << k << " " << v << "\n";
  if (auto e = p.error()) std::cout << "error: " << *e << "\n";
  return 0;
}

// clone_report [truth|chm] [--case NAME]... [--no-prior] [--frames]: the table's rows (true
// poses unless "chm"); --case runs only the named cases (evaluation runs are slow under Xvfb),
// FC_OCCLUSION_FILL=1 turns AnalyserOptions::occlusionFill on (yaw ±30°: 0.66 / 2.74 % against 0.71 / 3.28 %),
// --frames prints the tracker's per-frame pose error against the truth (FramePoseDiagnostics).
// --field runs fieldEvaluationCases() (expressions by core/synth's ExpressionField, not the rig;
// the face carries a dark MouthCavity), --face MESH evaluates another FaceMesh face (its rig
// from the landmarks.json beside it), --cavity adds the mouth cavity to the standard cases.
int main(int argc, char** argv) {
  if (argc > 3 && std::string(argv[1]) == "side") return sideBySide(argc, argv);
  bool truth = true, noPrior = false, frames = false, field = false, withCavity = false, autoRig = false;
  std::string facePath;
  std::set<std::string> only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "chm") truth = false;
    else if (a == "truth") truth = true;
    else if (a == "--no-prior") noPrior = true;
    else if (a == "--frames") frames = true;
    else if (a == "--field") field = withCavity = true;
    else if (a == "--cavity") withCavity = true;
    else if (a == "--face" && i + 1 < argc) facePath = argv[++i];
    else if (a == "--case" && i + 1 < argc) only.insert(argv[++i]);
    else if (a == "--auto-rig") autoRig = true;
    else {
      std::cerr << "unknown argument " << a << "\nusage: clone_report [truth|chm] [--case NAME]... [--no-prior] [--frames]"
                   " [--field] [--cavity] [--face MESH]\n"
                   "       clone_report side <video> <out-prefix> <frame>...\n";
      return 2;
    }
  }
  const auto path = facePath.empty() ? builtinAvatarPath() : std::filesystem::path(facePath);
  AvatarMesh mesh = loadAvatarMesh(path);
  // --auto-rig: the correspondences placed by core/autorig (issue 19), to compare with landmarks.json's.
  std::vector<Correspondence> corr;
  if (autoRig) {
#ifdef FC_HAVE_AUTORIG
    const AutoPlacement placed = autoPlaceCorrespondences(mesh);
    // FC_AUTORIG_DROP_LOW=1: leave out the points flagged low-confidence (as an artist who
    // removed them instead of checking them would).
    const bool dropLow = std::getenv("FC_AUTORIG_DROP_LOW") && std::atoi(std::getenv("FC_AUTORIG_DROP_LOW"));
    for (const PlacedPoint& p : placed.points)
      if (p.vertex >= 0 && !(dropLow && p.lowConfidence)) corr.push_back({p.feature, p.vertex});
    std::cout << "auto-placed rig: " << corr.size() << " points\n";
#else
    std::cerr << "--auto-rig: built without core/autorig\n";
    return 2;
#endif
  } else {
    corr = seedCorrespondences(mesh.vertexCount(), landmarksPathFor(path));
  }
  Rig rig = makeRig(mesh, path.string(), corr, WidthRule::Constant);
  // FC_RASTER=1: core's software renderer instead of VTK (the second renderer).
  const AvatarMesh drawn = withCavity ? MouthCavity().addTo(mesh) : mesh;
  std::unique_ptr<SyntheticRenderer> rendererPtr;
  if (std::getenv("FC_RASTER") && std::atoi(std::getenv("FC_RASTER")))
    rendererPtr = std::make_unique<RasterSyntheticRenderer>(drawn);
  else
    rendererPtr = std::make_unique<VtkSyntheticRenderer>(drawn);
  SyntheticRenderer& renderer = *rendererPtr;
  for (const auto& c : field ? fieldEvaluationCases() : standardEvaluationCases()) {
    if (!only.empty() && !only.count(c.name)) continue;
    EvaluationOptions o; o.poseFromTruth = truth;
    if (noPrior) o.analyser.stabilised.useShapePrior = false;
    if (const char* e = std::getenv("FC_NOISE")) o.sensorNoiseGrey = std::atof(e);
    if (const char* e = std::getenv("FC_HP")) o.analyser.lk.highPassSigma = std::atof(e);
    if (const char* e = std::getenv("FC_WIN")) o.analyser.lk.window = std::atoi(e);
    if (const char* e = std::getenv("FC_FB")) o.analyser.lk.fbThresholdPx = std::atof(e);
    if (const char* e = std::getenv("FC_LIDWIN")) o.analyser.lk.eyelidWindow = std::atoi(e);
    if (const char* e = std::getenv("FC_SEED2")) o.analyser.lk.secondSeedAboveFbPx = std::atof(e);
    if (std::getenv("FC_PRIOR_SELF") && std::atoi(std::getenv("FC_PRIOR_SELF")))
      o.prior = std::make_shared<FaceShapePrior>(loadFaceShapePrior(path, landmarksPathFor(path)));
    if (const char* e = std::getenv("FC_SHAPE_FIT")) o.analyser.fitShapePrior = std::atoi(e) != 0;
    if (const char* e = std::getenv("FC_SHAPE_NOISE")) o.analyser.shapeFitNoiseIod = std::atof(e);
    if (const char* e = std::getenv("FC_RELIEF")) o.analyser.faceRelief = std::atoi(e) != 0;
    if (const char* e = std::getenv("FC_TRANSFER")) o.analyser.transferTrackerMotion = std::atoi(e) != 0;
    if (const char* e = std::getenv("FC_OCCLUSION_FILL")) o.analyser.occlusionFill = std::atoi(e) != 0;
    if (const char* e = std::getenv("FC_DETSTART")) o.startFromDetector = std::atoi(e) != 0;
    // The landmark fusion's parameters (issue 17), for choosing them on the training faces.
    if (const char* e = std::getenv("FC_FUSE")) o.analyser.fusion.enabled = std::atoi(e) != 0;
    if (const char* e = std::getenv("FC_FUSE_MIRROR")) o.analyser.fusion.mirror = std::atoi(e) != 0;
    if (const char* e = std::getenv("FC_FUSE_A")) o.analyser.fusion.deadZoneIod = std::atof(e);
    if (const char* e = std::getenv("FC_FUSE_B")) o.analyser.fusion.fullTrustIod = std::atof(e);
    if (const char* e = std::getenv("FC_FUSE_G")) o.analyser.fusion.networkGain = std::atof(e);
    if (const char* e = std::getenv("FC_FUSE_POINTS")) {  // comma-separated feature indices
      o.analyser.fusion.points.clear();
      for (const char* q = e; *q;) {
        char* end = nullptr;
        o.analyser.fusion.points.push_back(int(std::strtol(q, &end, 10)));
        q = *end ? end + 1 : end;
      }
    }
    // The eyelid profile's parameters (eyelid_profile.h), the stabilised frame's border and the
    // brows' LK window (issue 17), for choosing them on the training faces.
    if (const char* e = std::getenv("FC_LID")) o.analyser.eyelids.enabled = std::atoi(e) != 0;
    if (const char* e = std::getenv("FC_LID_HW")) o.analyser.eyelids.halfWidthPx = std::atoi(e);
    if (const char* e = std::getenv("FC_LID_MARGIN")) o.analyser.eyelids.marginPx = std::atof(e);
    if (const char* e = std::getenv("FC_LID_MIN")) o.analyser.eyelids.minContrast = std::atof(e);
    if (const char* e = std::getenv("FC_LID_SHUT_DARK")) o.analyser.eyelids.shutDarkShare = std::atof(e);
    if (const char* e = std::getenv("FC_LID_DARK")) o.analyser.eyelids.darkBandWhenFaded = std::atoi(e) != 0;
    if (const char* e = std::getenv("FC_LID_SHUT")) o.analyser.eyelids.shutShare = std::atof(e);
    if (const char* e = std::getenv("FC_BORDER")) o.analyser.stabilised.extendBorder = std::atoi(e) != 0;
    if (const char* e = std::getenv("FC_BORDER_PX")) o.analyser.stabilised.extendBorderPx = std::atof(e);
    if (const char* e = std::getenv("FC_BROWWIN")) o.analyser.lk.browWindow = std::atoi(e);
    if (const char* e = std::getenv("FC_XW")) o.analyser.lk.mouthCornerExtrapolationWindow = std::atoi(e);
    // FC_STAB_IOD=N: the stabilised frame's eye distance in pixels (0: the width rule, FC_STAB_W).
    if (const char* e = std::getenv("FC_STAB_IOD")) o.analyser.stabilised.iodPx = std::atof(e);
    if (const char* e = std::getenv("FC_STAB_W")) o.analyser.stabilised.width = std::atoi(e);
    if (const char* e = std::getenv("FC_LK_MASK")) o.analyser.lk.maskNoSurface = std::atoi(e) != 0;
    if (const char* e = std::getenv("FC_SURFACE_W")) o.analyser.stabilised.surfaceWidth = std::atof(e);
    if (const char* e = std::getenv("FC_NOSURF_NEUTRAL")) {  // 1: every pixel without a surface; 2: above the eyes only
      o.analyser.stabilised.noSurfaceFromNeutral = std::atoi(e) != 0;
      o.analyser.stabilised.noSurfaceAboveEyesOnly = std::atoi(e) == 2;
    }
    // FC_DUMP_STAB=PREFIX: every 10th stabilised frame as PREFIX<case>_<frame>.png, 3× enlarged,
    // the pixels without a surface in purple.
    if (const char* dump = std::getenv("FC_DUMP_STAB"))
      o.onAnalysedFrame = [prefix = std::string(dump), name = c.name](int frame, const FaceAnalyser& an, const Analysis&) {
        const StabilisedFace* sf = an.stabilisedFace();
        if (frame % 10 || !sf || an.lastStabilised().empty()) return;
        cv::Mat im;
        cv::cvtColor(an.lastStabilised(), im, cv::COLOR_GRAY2BGR);
        for (int y = 0; y < im.rows; ++y)
          for (int x = 0; x < im.cols; ++x)
            if (!sf->headPoint(cv::Point2f(float(x), float(y)))) im.at<cv::Vec3b>(y, x) = cv::Vec3b(80, 0, 80);
        cv::resize(im, im, cv::Size(), 3, 3, cv::INTER_NEAREST);
        cv::imwrite(prefix + name + "_" + std::to_string(frame) + ".png", im);
      };
    if (const char* e = std::getenv("FC_FUSE_RESEED")) o.analyser.fusion.reseedLk = std::atoi(e) != 0;
    auto r = evaluateCloning(renderer, rig, c, o);
    std::cout << r.caseName << " pose=" << r.poseSource << " frames=" << r.frames << " measured=" << r.measuredFrames
              << " lost=" << r.lostFrames << " err mean=" << r.meanErrorPct << " p95=" << r.p95ErrorPct
              << " max=" << r.maxErrorPct << " moving=" << r.meanErrorMovingPct << " cross mean=" << r.meanCrossTalkPct
              << " p95=" << r.p95CrossTalkPct << " max=" << r.maxCrossTalkPct << " rot=" << r.maxRotationDeg
              << " poseErr=" << r.meanPoseErrorDeg << "\n  per feature:";
    for (double e : r.meanErrorPerFeaturePct) std::cout << " " << e;
    std::cout << "\n  gain " << r.gain << ":";
    for (const auto& [name, g] : r.gainPerExpression) std::cout << " " << name << "=" << g;
    std::cout << "\n  gain per feature:";
    for (double g : r.gainPerFeature) std::cout << " " << g;
    for (const auto& [name, gains] : r.gainPerExpressionFeature) {
      std::cout << "\n  gain per feature of " << name << ":";
      for (double g : gains) std::cout << " " << g;
    }
    std::cout << "\n";
    if (frames) {
      std::cout << "  tracker scale " << r.trackerScale << "\n  frame yawErr pitchErr rollErr shiftX shiftY shiftZ(mm) reproj%IOD cross%IOD\n";
      for (const auto& d : r.perFrame)
        std::cout << "  " << d.index << " " << d.rotationError.yaw << " " << d.rotationError.pitch << " "
                  << d.rotationError.roll << " " << d.faceShiftMm.x() << " " << d.faceShiftMm.y() << " "
                  << d.faceShiftMm.z() << " " << d.reprojectionPct << " " << d.crossTalkPct << "\n";
    }
  }
}
