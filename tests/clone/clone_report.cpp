#include "core/clone/clone_evaluation.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/update_rig.h"
#include "ui/render/vtk_synthetic_renderer.h"
#include <iostream>
using namespace fc;
int main(int argc, char** argv) {
  const auto path = builtinAvatarPath();
  AvatarMesh mesh = loadAvatarMesh(path);
  Rig rig = makeRig(mesh, path.string(), seedCorrespondences(mesh.vertexCount(), landmarksPathFor(path)), WidthRule::Constant);
  VtkSyntheticRenderer renderer(mesh);
  bool truth = argc < 2 || std::string(argv[1]) != "chm";
  for (const auto& c : standardEvaluationCases()) {
    EvaluationOptions o; o.poseFromTruth = truth;
    if (argc > 2) o.analyser.stabilised.useShapePrior = false;
    auto r = evaluateCloning(renderer, rig, c, o);
    std::cout << r.caseName << " pose=" << r.poseSource << " frames=" << r.frames << " measured=" << r.measuredFrames
              << " lost=" << r.lostFrames << " err mean=" << r.meanErrorPct << " p95=" << r.p95ErrorPct
              << " max=" << r.maxErrorPct << " moving=" << r.meanErrorMovingPct << " cross mean=" << r.meanCrossTalkPct
              << " p95=" << r.p95CrossTalkPct << " max=" << r.maxCrossTalkPct << " rot=" << r.maxRotationDeg
              << " poseErr=" << r.meanPoseErrorDeg << "\n  per feature:";
    for (double e : r.meanErrorPerFeaturePct) std::cout << " " << e;
    std::cout << "\n";
  }
}
