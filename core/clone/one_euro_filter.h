#pragma once
// The One-Euro filter (Casiez, Roussel & Vogel, CHI 2012): a first-order low-pass whose cutoff
// rises with the signal's speed, so a still face does not jitter (low cutoff) and a fast
// expression does not lag (high cutoff). Users of every peer tracker ask for exactly this.
// Hand-written: it is a dozen lines, and neither OpenCV nor Eigen ships it.
//
// Settings, in the units of the filtered value (δv is in inter-ocular distances, "IOD"):
//   minCutoffHz  cutoff at rest. Lower = less jitter on a still face, more lag when it starts.
//   beta         how fast the cutoff grows with speed: cutoff = minCutoffHz + beta · |dx/dt|
//                (|dx/dt| in IOD per second). Higher = less lag on fast expressions.
//   derivativeCutoffHz  low-pass on the speed estimate itself (1 Hz in the paper).
// The defaults were chosen with bench/clone_bench's jitter/lag figures (docs/cloning.md).

#include <Eigen/Core>
#include <vector>

namespace fc {

struct OneEuroSettings {
  double minCutoffHz = 1.5;
  double beta = 2.0;
  double derivativeCutoffHz = 1.0;
  bool operator==(const OneEuroSettings& o) const {
    return minCutoffHz == o.minCutoffHz && beta == o.beta && derivativeCutoffHz == o.derivativeCutoffHz;
  }
};

class OneEuroFilter {
 public:
  explicit OneEuroFilter(OneEuroSettings s = {}) : s_(s) {}
  // Filters sample x taken at time tSec (seconds, increasing). The first sample passes through.
  double filter(double x, double tSec);
  void reset() { primed_ = false; }
  void setSettings(const OneEuroSettings& s) { s_ = s; }

 private:
  OneEuroSettings s_;
  bool primed_ = false;
  double x_ = 0, dx_ = 0, t_ = 0;
};

// One independent filter per coefficient of a matrix (e.g. δv: features × 3), so every
// coordinate adapts its cutoff to its own speed.
class OneEuroFilterBank {
 public:
  explicit OneEuroFilterBank(OneEuroSettings s = {}) : s_(s) {}
  // Resets itself when the shape changes.
  Eigen::MatrixXd filter(const Eigen::MatrixXd& x, double tSec);
  void reset() { filters_.clear(); }
  void setSettings(const OneEuroSettings& s);

 private:
  OneEuroSettings s_;
  Eigen::Index rows_ = 0, cols_ = 0;
  std::vector<OneEuroFilter> filters_;
};

}  // namespace fc
