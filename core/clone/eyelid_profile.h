#pragma once
// The eyelids read from the lids' edges along a vertical profile through the eye, in the
// pose-stabilised frame, instead of LK (issue 17).
//
// Why not LK. At the stabilised width the eye opening is 6–12 pixels tall and a blink moves
// the upper lid by most of that. An LK window at the lid point covers the opening and the lower
// lid, which hardly move, and the opening's content (iris, sclera) is squeezed or covered as the
// lid comes down: an appearance change LK cannot follow. It read the upper lids at ≈ 0.4 of their
// motion on the population's training faces (CHM, still head).
//
// What is measured instead. A strip of a few columns through the two lid points is averaged
// into one profile (rows). The upper lid's margin is where it turns from skin to the darker
// eye going down (the strongest negative derivative near the neutral upper lid), the lower
// lid's where it turns back (the strongest positive one near the neutral lower lid), each to a
// fraction of a row by a parabola. Each frame the lower edge is found first, then the upper
// edge above it; a lid moves by its edge's shift from neutral. When the upper edge has faded
// under shutShare of its neutral strength, measured against the lower edge's own fading (a
// turned head's far eye weakens both), the eye is shut: the upper lid lies on the lower.
// An eye whose edges are too faint at neutral (minContrast) keeps LK's lid points.
// The lids' x is the neutral x moved with the eye's corners (LK's), so a residual rigid shift
// of the stabilised frame moves the lids as it moves the corners (and is removed with them).

#include "core/clone/feature_tracker.h"

#include <opencv2/core.hpp>

#include <array>
#include <vector>

namespace fc {

struct EyelidOptions {
  bool enabled = true;
  int halfWidthPx = 2;    // strip columns either side of the lid points' mean x (stabilised px)
  double marginPx = 3;    // rows beyond the neutral lid points searched for the edges
  // Chosen on the population's 16 training faces (docs/cloning.md, "Issue 17: the eyelids"):
  // neutral edges weaker than this (grey levels per row) are no evidence: such an eye keeps LK.
  double minContrast = 4;
  // An upper edge weaker than this share of its neutral strength (relative to the lower edge's
  // share: see read() in the .cpp) is gone: the eye is shut.
  double shutShare = 0.8;
  // A closing lid covers the eye's dark opening with its skin, so the share of the opening (the
  // rows between the neutral lid edges) still as dark as at neutral, measured from the skin above
  // the upper lid, tells how far the lid has come down. When the upper step fades (shutShare),
  // the lid is put there, (share − shutDarkShare) / (1 − shutDarkShare) of the neutral opening
  // above the lower lid, instead of on the lower lid: a brow raise stretches the lid and moves
  // its margin, the step fades with the eye open, and the old rule read the eye shut (training
  // faces, held raise: 1–2 % IOD of false δv on voc007676_blonde, kpa_wayne, bald_b_2, bald_d_1;
  // a test face's avatar shut an eye when the brows rose). Chosen on the 16 training faces
  // (docs/cloning.md, session 14): the held raise's false δv 0.62 → 0.17 % IOD, the upper lids'
  // error 0.64 / 0.91 → 0.41 / 0.42 % (still), 1.60 / 1.38 → 0.77 / 0.85 % (moving), false δv
  // 0.231 → 0.174 % / 0.908 → 0.801 %; the blink reads smaller (0.81 → 0.73 still, 0.85 → 0.75
  // moving): a shut lid's lashes and fold keep part of the opening dark. shutDarkShare 0 / 0.3 /
  // 0.5 / 0.7 / 0.85: blink 0.65 / 0.71 / 0.73 / 0.75 / 0.75, error on moving points 1.587 /
  // 1.576 / 1.576 / 1.581 / 1.582 %.
  bool darkBandWhenFaded = true;
  double shutDarkShare = 0.5;  // the dark share read as shut (a closed eye stays this dark)
};

class EyelidProfile {
 public:
  explicit EyelidProfile(EyelidOptions options = {}) : opt_(options) {}
  const EyelidOptions& options() const { return opt_; }

  // The neutral stabilised image and feature points (extendedFeaturePoints() order).
  void reset(const cv::Mat& neutral, const std::vector<cv::Point2f>& neutralPoints);
  // Replaces the lid points (12–15) of `points` (LK's, same order) by this frame's reading
  // where the eye's edges were measurable at neutral; the others are left as they are.
  void measure(const cv::Mat& stabilised, std::vector<TrackedPoint>& points) const;

  struct Reading {
    bool valid = false;
    double upperShiftPx = 0, lowerShiftPx = 0;  // rows, down positive
  };
  // One eye's reading (0 = the subject's right, 1 = left), the strip moved sideways by
  // columnShiftPx.
  Reading read(const cv::Mat& stabilised, int eye, double columnShiftPx = 0) const;

 private:
  struct Edge {
    bool found = false;
    double row = 0, strength = 0;  // stabilised row; grey levels per row
  };
  struct Eye {
    bool usable = false;
    int upper = 0, lower = 0, outer = 0, inner = 0;  // extendedFeaturePoints() indices
    double x = 0, upperY = 0, lowerY = 0;              // the lid points at neutral
    Edge upperEdge, lowerEdge;                         // at neutral
    double skin = 0, opening = 0;  // at neutral: mean grey above the upper edge, between the edges
    bool openingMeasured = false;  // both means were measured (≥ 1 row each) and the opening is darker
  };
  // The profile's mean over rows [from, to] (stabilised rows); false when fewer than 1 row.
  static bool meanOver(const std::vector<float>& profile, double firstRow, double from, double to, double& mean);
  // The strip's profile, one value per row from firstRow; false if the strip is off the image.
  bool profile(const cv::Mat& grey, const Eye& eye, double columnShiftPx, std::vector<float>& out,
               double& firstRow) const;
  // The strongest edge of a sign (−1: bright above, dark below) between rows from and to.
  static Edge edge(const std::vector<float>& profile, double firstRow, double from, double to, int sign);

  EyelidOptions opt_;
  std::array<Eye, 2> eyes_{};
  std::vector<cv::Point2f> neutralPoints_;
};

}  // namespace fc
