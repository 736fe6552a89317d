#pragma once
// The paper's Fig. 2 check of the width rules, and the same comparison on the default face.
// Shared by the tests (which assert the behaviours) and width_rules_report (which prints the
// tables in docs/width-rules.md and draws the plot).

#include "core/mesh/avatar_mesh.h"
#include "core/rig/rig.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fc::experiment {

// ---- Fig. 2: points on a straight baseline, 5 of them moved onto a curve -------------------
struct Fig2Options {
  int points = 100;
  int centres = 5;
  double length = 1.0;        // baseline [0, length] on the x axis: the unit of the experiment
  double amplitude = 0.15;    // desired curve y = amplitude·length·sin(2π x / length)
  int trials = 200;
  std::uint64_t seed = 2024;
  double constantSigma = 0.1; // × length, for the Constant rule
  bool pinCentres = false;
  int polynomialDegree = -1;
};

struct Fig2Trial {
  Positions rest;                // points×3, on y = z = 0
  std::vector<int> centres;      // indices into rest, sorted by x
  std::vector<int> labels;       // K-means clusters
};

Fig2Trial makeFig2Trial(const Fig2Options& o, std::uint64_t trialSeed);
double fig2Curve(const Fig2Options& o, double x);

struct Fig2Result {
  Positions moved;               // points×3 after the RBF (empty if ill-conditioned)
  std::vector<ClusterWidth> widths;
  bool illConditioned = false;
};
Fig2Result runFig2Trial(const Fig2Options& o, const Fig2Trial& t, WidthRule rule);

struct RuleScore {
  WidthRule rule;
  double rmsBetween = 0;     // RMS error of non-centre points between the first and last centre, ÷ length
  double rmsGap45 = 0;       // the same, only between the 4th and 5th centre (the gap the paper points at)
  double rmsAll = 0;         // every non-centre point, extrapolation included
  double medianBetween = 0;  // median over trials of each trial's rmsBetween (robust to the few blow-ups)
  double meanSigma = 0;      // mean width, ÷ length (unit-less rules are not divided)
  int illConditioned = 0;    // trials whose RBF system was rejected
  int trials = 0;
};
std::vector<RuleScore> runFig2(const Fig2Options& o, const std::vector<WidthRule>& rules);

// The σ (÷ length) that minimises rmsBetween of the Constant rule on a separate set of seeds.
double tuneConstantFig2(Fig2Options o, int tuningTrials = 100);

// ---- The face: a smile made analytically on the default avatar -----------------------------
// Target field: both mouth corners pulled up, out and back with a compact (Wendland-type, not
// Gaussian, so no rule is favoured) fall-off of radius `radius`; lips follow a little.
struct SmileTarget {
  double radius = 28.0;       // mesh units (≈ mm)
  double lift = 6.0, spread = 3.5, back = 2.5;
};
Positions smileDisplacement(const Positions& rest, const std::vector<Correspondence>& corr, const SmileTarget& s = {});
// A second target, to check that what was tuned on the smile carries over: both brows raised
// (inner ends more), upper lids following a little, with the same compact fall-off.
Positions browRaiseDisplacement(const Positions& rest, const std::vector<Correspondence>& corr, double scale = 1.0);

enum class FaceTarget { Smile, BrowRaise };

struct FaceScore {
  WidthRule rule;
  double meanAll = 0, rmsAll = 0, maxAll = 0;  // over non-feature vertices (mesh units)
  double rmsRegion = 0;                         // over vertices the target moves by > 0.5
  double meanSigma = 0;
  bool illConditioned = false;
};
// The error of not deforming at all (RMS of the target over non-feature vertices): the scale
// every FaceScore is read against.
double faceSmileBaseline(const AvatarMesh& mesh, const std::vector<Correspondence>& corr,
                         FaceTarget target = FaceTarget::Smile);
// scale multiplies the mesh (and target) before the rig is built: the literal Mahalanobis
// reading is the only rule whose result depends on it. Errors are divided back by scale.
FaceScore runFaceSmile(const AvatarMesh& mesh, const std::vector<Correspondence>& corr, WidthRule rule,
                       double scale = 1.0, double constantSigma = 20.0, const KMeansOptions& km = {},
                       int polynomialDegree = -1, FaceTarget target = FaceTarget::Smile);

}  // namespace fc::experiment
