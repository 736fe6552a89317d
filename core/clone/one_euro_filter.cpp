#include "core/clone/one_euro_filter.h"

#include <cmath>

namespace fc {
namespace {

// Smoothing factor of an exponential low-pass with this cutoff for a step of dt seconds.
double alpha(double cutoffHz, double dt) {
  const double tau = 1.0 / (2.0 * M_PI * cutoffHz);
  return 1.0 / (1.0 + tau / dt);
}

}  // namespace

double OneEuroFilter::filter(double x, double tSec) {
  if (!primed_) {
    primed_ = true;
    x_ = x;
    dx_ = 0;
    t_ = tSec;
    return x;
  }
  // A repeated or backwards timestamp would divide by zero: treat it as a tiny step.
  const double dt = tSec > t_ ? tSec - t_ : 1e-6;
  t_ = tSec;
  const double dx = (x - x_) / dt;
  dx_ += alpha(s_.derivativeCutoffHz, dt) * (dx - dx_);
  const double cutoff = s_.minCutoffHz + s_.beta * std::abs(dx_);
  x_ += alpha(cutoff, dt) * (x - x_);
  return x_;
}

Eigen::MatrixXd OneEuroFilterBank::filter(const Eigen::MatrixXd& x, double tSec) {
  if (x.rows() != rows_ || x.cols() != cols_ || filters_.empty()) {
    rows_ = x.rows();
    cols_ = x.cols();
    filters_.assign(size_t(rows_ * cols_), OneEuroFilter(s_));
  }
  Eigen::MatrixXd out(rows_, cols_);
  for (Eigen::Index r = 0; r < rows_; ++r)
    for (Eigen::Index c = 0; c < cols_; ++c) out(r, c) = filters_[size_t(r * cols_ + c)].filter(x(r, c), tSec);
  return out;
}

void OneEuroFilterBank::setSettings(const OneEuroSettings& s) {
  s_ = s;
  for (auto& f : filters_) f.setSettings(s);
}

}  // namespace fc
