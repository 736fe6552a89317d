#pragma once
// Tracking the feature points in the pose-stabilised frame with OpenCV's pyramidal
// Lucas–Kanade (calcOpticalFlowPyrLK): the library does the flow; this file decides which
// flow to believe.
//   - Anchored: every frame, each point is tracked from the NEUTRAL template (the stabilised
//     neutral frame), seeded with its last position, so errors never accumulate (no drift):
//     this is the re-anchoring to the neutral template.
//   - Forward–backward check (Kalal et al. 2010): the point found is tracked back; if it
//     does not come home within fbThresholdPx the match is not trusted.
//   - Fallback: an expression can change the appearance too much for the neutral template
//     (an open mouth shows teeth), so an untrusted anchored match is retried frame-to-frame
//     from the previous stabilised image (which looks like the current one), FB-checked too.
//   - Otherwise the point holds its last position and its confidence decays; held too long
//     (confidence < 0.1) it returns to neutral.
// Each anchored match is tried from two seeds, the last position and the neutral one.
// Confidence per point, in [0, 1]: 1/(1 + (fb/threshold)²) for an anchored match (so ≥ 0.5),
// half that for a frame-to-frame one, and the previous confidence × 0.5 for a held point.
//
// Shading. LK assumes brightness constancy, but when the head turns under a fixed light the
// shading changes slowly across the face and drags the flow: at ±30° of yaw that was most of
// the expression cross-talk (VTK-rendered ground truth, docs/cloning.md). So LK runs on a
// high-pass image (minus a Gaussian blur), which keeps the texture and edges and drops the
// slow shading.

#include <opencv2/core.hpp>

#include <vector>

namespace fc {

struct FeatureTrackOptions {
  // LK window side (stabilised pixels; ≈ 1/7 IOD at the default width). 9, not 15: an
  // expression moves the skin unevenly (a brow more than the skin beside it, a lid over a still
  // eye), and a wider window reads the mean motion of all it covers. On the population's
  // training faces (still head, CHM) gains 0.67 → 0.75 over all kinds, brows 0.62 → 0.80,
  // blink 0.14 → 0.41; 7 lost one face's eye corners (docs/cloning.md, "Issue 17").
  int window = 9;
  // The eyelid points (extendedFeaturePoints() 12–15) with a window of their own (0: window).
  // Off: 5 read blinks larger on the training faces' still head (gain 0.41 → 0.49) but not
  // under head motion (one face over-read at 2.1, error on moving points 3.86 → 3.91 % IOD).
  int eyelidWindow = 0;
  // The brow points (0–3) with a window of their own (0: window). Off: 7 read the brows larger
  // on the training faces' still head (brow raise 0.83 → 0.85, outer brows 0.70 → 0.84: a
  // smaller window reaches the stabilised frame's black border less) but not under head motion
  // (error on moving points 2.38 → 2.58 % IOD, false δv 0.91 → 0.99 %).
  int browWindow = 0;
  int pyramidLevels = 3;       // LK pyramid levels above the base
  double fbThresholdPx = 1.0;  // forward–backward error above which a match is not trusted
  int maxIterations = 30;
  double epsilon = 0.01;
  // The second (neutral) seed is tried only when the first match's forward–backward error is
  // above this (pixels); 0 = always try both.
  double secondSeedAboveFbPx = 0.5;
  double highPassSigma = 3;  // stabilised pixels (≈ 1/30 IOD); 0 = LK on the raw image
  // With reset's surface mask: the high pass is normalised over the pixels with a surface (the
  // blur of the masked image over the blur of the mask) and the pixels without one are flat
  // mid-grey, so they carry no gradient and LK's windows ignore them (the stabilised frame's
  // black border beside the outer brows is no edge). Off: on the training faces it lifts the
  // brows (still brow raise 0.83 → 0.88, lowering 0.77 → 0.84; moving raise 0.80 → 0.89) and
  // lowers the error on moving points, but the moving head's false δv rises 0.91 → 0.98 % IOD
  // and its brow lowering falls 0.64 → 0.46 (docs/cloning.md, session 10).
  bool maskNoSurface = false;
  // The mouth corners' motion, extrapolated from a second anchored match with this larger
  // window (0 = off). LK's translation is the mean motion of all its window covers, weighted by
  // the texture; a smile's or pucker's motion peaks at the corner and falls off along the lips
  // and the cheek, so a 9 px window reads ≈ 0.85 of it even with true poses. The window's mean
  // of a smooth peak is ≈ peak − k·side², so two sides give the peak (Richardson
  // extrapolation); a motion that is the same across both windows (a pose error, the rigid
  // motion) comes out unchanged. Chosen on the training faces (CHM, still head): 13 lifts the
  // smile 0.82 → 0.88 and the pucker 0.88 → 0.94 with the error and the false δv unchanged; 17
  // less (0.87); on the brows and lips it added more noise than gain (docs/cloning.md, session 13).
  int mouthCornerExtrapolationWindow = 13;
};

struct TrackedPoint {
  cv::Point2f position;   // stabilised pixels
  float confidence = 0;
  enum class Source { Anchored, FrameToFrame, Held } source = Source::Anchored;
  float fbErrorPx = 0;
};

class FeatureTracker {
 public:
  explicit FeatureTracker(FeatureTrackOptions options = {}) : opt_(options) {}
  // The neutral stabilised image and the feature positions in it (NaN = absent: never tracked).
  // surfaceMask (CV_8U, the stabilised size, nonzero = a surface there; maskNoSurface only).
  void reset(const cv::Mat& neutral, const std::vector<cv::Point2f>& neutralPoints,
             const cv::Mat& surfaceMask = cv::Mat());
  // One stabilised frame. Returns one entry per neutral point (absent points: confidence 0).
  const std::vector<TrackedPoint>& track(const cv::Mat& stabilised);
  const std::vector<TrackedPoint>& points() const { return points_; }
  // Moves the points' last positions (the next frame's first seed and frame-to-frame start),
  // e.g. to where another measurement put them (landmark_fusion.h). Absent points stay absent.
  void reseed(const std::vector<cv::Point2f>& positions);
  const std::vector<cv::Point2f>& neutralPoints() const { return neutral_; }
  bool ready() const { return !neutralPyr_.empty(); }

 private:
  // Tracks `from` (in pyrA) into pyrB and back; per point: found position, FB error (inf if lost).
  void trackFb(const std::vector<cv::Mat>& pyrA, const std::vector<cv::Mat>& pyrB, const std::vector<cv::Point2f>& from,
               std::vector<cv::Point2f>& seed, std::vector<float>& fb, int window);
  // One frame's matching of the points whose window is `window`, into points_.
  void trackGroup(const std::vector<cv::Mat>& pyr, int window);
  int windowOf(size_t point) const;
  // The mouth corners' Richardson step (mouthCornerExtrapolationWindow), after trackGroup.
  void extrapolateMouthCorners(const std::vector<cv::Mat>& pyr);

  // LK's pyramid of `grey`, high-passed first (see "Shading" above).
  void buildPyramid(const cv::Mat& grey, std::vector<cv::Mat>& pyr) const;

  FeatureTrackOptions opt_;
  cv::Mat mask_, maskBlur_;  // maskNoSurface: the surface mask (CV_32F 0/1) and its blur
  std::vector<cv::Mat> neutralPyr_, prevPyr_;
  std::vector<cv::Point2f> neutral_;
  std::vector<TrackedPoint> points_;
};

}  // namespace fc
