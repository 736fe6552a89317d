#pragma once
// Joins the paper's LK track (feature_tracker.h) with the landmark network's per-frame
// reading (stabilised_landmarks.h), point by point, in stabilised pixels (issue 17).
//
// The two fail differently. LK is precise and smooth for small motion but under-reads large,
// appearance-changing motion (mouth opening, blink). The network finds large motion in every
// frame but has a few % IOD of jitter and its own bias per face. So each displacement from
// neutral is LK's, moved toward the network's by a weight that grows with their disagreement:
//     r = g·(net − net₀) − (lk − lk₀),   w = clamp((|r| − a) / (b − a), 0, 1),
//     fused = lk + w·r
// (a, b in IODs): within a the network's jitter is ignored and LK's precision kept; past b
// the network's reading is taken as it is. A point LK holds (no trusted match) takes the
// network's reading. net₀ is the network's mean over the neutral calibration frames, so its
// bias on this face cancels. g corrects the network's pull toward its mean face. a, b and g
// were chosen on the population's training faces (docs/cloning.md, "Issue 17").

#include "core/clone/feature_tracker.h"

#include <opencv2/core.hpp>

#include <vector>

namespace fc {

struct LandmarkFusionOptions {
  // Chosen on the population's 16 training faces (docs/cloning.md, "Issue 17"): with the CHM,
  // error on moving points 2.11 → 2.03 % IOD on a still head, 4.50 → 3.86 % on a moving one.
  bool enabled = true;
  bool mirror = false;         // the network also on the mirrored crop (2× its cost)
  double deadZoneIod = 0.06;   // a: disagreement below which LK alone is kept
  double fullTrustIod = 0.15;  // b: disagreement from which the network alone is taken
  // g: the network under-reads motion on these faces (mouth opening alone: gain ≈ 0.6).
  double networkGain = 1.3;
  bool reseedLk = true;        // LK's next search starts from the fused position
  // The extendedFeaturePoints() indices fused; the others stay LK's. Empty: all of them.
  // The mouth only: on the brows and eyelids the network's readings were no evidence of
  // anything (training faces, still head, network alone: gains brow raise −0.01, blink 0.03),
  // and fusing every point made the still-head gains worse (all kinds 0.67 → 0.59).
  std::vector<int> points = {8, 9, 10, 11};
};

class LandmarkFusion {
 public:
  explicit LandmarkFusion(LandmarkFusionOptions options = {}) : opt_(options) {}
  const LandmarkFusionOptions& options() const { return opt_; }

  // neutral: the neutral stabilised feature positions (NaN = absent); iodPx: the face's IOD
  // in stabilised pixels. Starts a new neutral for the network.
  void reset(const std::vector<cv::Point2f>& neutral, double iodPx);
  // One neutral frame's network reading: folded into net₀ (running mean).
  void addNeutral(const std::vector<cv::Point2f>& network);
  bool hasNeutral() const { return neutralFrames_ > 0; }
  // LK's points and the network's reading of the same frame → the fused points (LK's
  // confidence kept, raised to 0.5 where the network alone decided the position).
  std::vector<TrackedPoint> fuse(const std::vector<TrackedPoint>& lk, const std::vector<cv::Point2f>& network) const;

 private:
  LandmarkFusionOptions opt_;
  std::vector<cv::Point2f> neutral_, networkNeutral_;
  double iodPx_ = 1;
  int neutralFrames_ = 0;
};

}  // namespace fc
