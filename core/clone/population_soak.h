#pragma once
// The soak of issue 21: the generalised head tracker (CHM + landmark check, started and
// re-detected by the face detector as `facecloner track` does) run for many frames over the
// face population's faces, rendered by core's software renderer under the scripted motions,
// with induced occlusions (the occluder motions' hand), losses (black frames) and lighting
// jumps (the whole frame suddenly darker or brighter). Counts what matters for reliability:
// frames reported tracked while more than `silentErrorDeg` wrong (silent failures), losses
// reported as such, and resident memory across the run (flat: no growth case after case).
// Used by `facecloner soak --population` and tests/clone/soak_test.cpp (a short run).

#include "core/clone/rendered_pose_evaluation.h"
#include "core/synth/face_population.h"

#include <functional>
#include <string>
#include <vector>

namespace fc {

struct PopulationSoakOptions {
  long frames = 100000;                 // total; cases run until this many frames are tracked
  int caseFrames = 300;                 // each face × motion case resampled to this many frames
  std::vector<std::string> motions = {"occluder70", "yaw60", "shake_fast", "combined", "lighting"};
  int width = 640, height = 480;
  int lossEvery = 150, lossFrames = 10;  // black frames: lossFrames of them every lossEvery (not in a case's first)
  int lightJumpEvery = 100, lightJumpFrames = 20;  // the frame ×0.5 or ×1.6 for lightJumpFrames every lightJumpEvery
  double silentErrorDeg = 10;
  double noiseGrey = 2;                 // camera noise, as evaluate-pose
  double recoveryPerTurnDeg = -1;       // ≥ 0: overrides LandmarkCheck::recoveryPerTurnDeg (tuning runs)
  double suspectPerTurnDeg = -2;        // ≥ -1: overrides LandmarkCheck::suspectPerTurnDeg (tuning runs)
  int warmupCases = 5;                  // RSS is taken again after these (the first face under every motion:
                                        // its allocations are not a leak)
  // Called after each case with its per-frame result (`soak --per-frame`: to find the frames
  // of a silent failure; frame k of the result is frame k of the case, perturbations included).
  std::function<void(const struct PopulationSoakCase&, const PoseRunResult&)> onCaseFrames;
};

struct PopulationSoakCase {
  std::string face, motion;
  int frames = 0, lost = 0, silentFailures = 0;
  int blackFrames = 0, blackFramesLost = 0;  // the induced losses, and how many of them were reported lost
  double meanRotationError = 0;              // over frames reported tracked, degrees
  long rssAfter = 0;
};

struct PopulationSoakReport {
  long frames = 0, lost = 0, silentFailures = 0, blackFrames = 0, blackFramesLost = 0;
  double seconds = 0;
  // Bytes. RSS swings by ≈ 10 MB from case to case (a face's mesh, renderer and pyramids come
  // and go), so growth compares peaks, not two single readings: the largest RSS after any
  // warm-up case against the largest after any later case. A leak raises the later peak.
  long rssStart = 0, rssAfterWarmup = 0, rssEnd = 0, rssMax = 0;
  long rssWarmupMax = 0, rssMaxAfterWarmup = 0;
  std::vector<PopulationSoakCase> cases;
  // The "within 5 %" (0 until a case after the warm-up has run).
  double rssGrowth() const {
    return rssWarmupMax > 0 && rssMaxAfterWarmup > 0 ? double(rssMaxAfterWarmup - rssWarmupMax) / double(rssWarmupMax) : 0;
  }
};

// Cycles faces × motions until o.frames frames; `progress` is called after every case.
// Throws std::runtime_error when `faces` is empty.
PopulationSoakReport runPopulationSoak(const std::vector<PopulationFace>& faces, const PopulationSoakOptions& o,
                                       const std::function<void(const PopulationSoakReport&)>& progress = {});

}  // namespace fc
