#include "core/rig/rbf_deformer.h"

#include "core/rig/rig_error.h"

#include <Eigen/LU>
#include <Eigen/SVD>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace fc {
namespace {

int polynomialTerms(int degree) {
  switch (degree) {
    case -1: return 0;
    case 0: return 1;
    case 1: return 4;
    default: throw std::invalid_argument("RBF polynomial degree must be -1 (none), 0 or 1");
  }
}

}  // namespace

double RbfBasis::phi(int i, const Eigen::RowVector3d& x) const {
  const Eigen::RowVector3d d = x - centres.row(i);
  const double r2 = metric.empty() ? d.squaredNorm() : d * metric[size_t(i)] * d.transpose();
  return std::exp(-r2 / (2.0 * sigma[size_t(i)] * sigma[size_t(i)]));
}

RbfBasis rigBasis(const Rig& rig, const Positions& rest) {
  RbfBasis b;
  const int k = rig.featureCount();
  b.centres.resize(k, 3);
  b.sigma.resize(size_t(k));
  bool anyMetric = false;
  for (int i = 0; i < k; ++i) {
    const int v = rig.correspondences[size_t(i)].vertex;
    if (v < 0 || v >= rest.rows())
      throw RigError("correspondences[" + std::to_string(i) + "].vertex", "not a vertex of the mesh");
    b.centres.row(i) = rest.row(v);
    b.sigma[size_t(i)] = rig.effectiveSigma(i);
    if (i < int(rig.widths.size()) && !rig.widths[size_t(i)].metric.isIdentity(0)) anyMetric = true;
  }
  if (anyMetric) {
    b.metric.resize(size_t(k), Eigen::Matrix3d::Identity());
    for (int i = 0; i < k && i < int(rig.widths.size()); ++i) b.metric[size_t(i)] = rig.widths[size_t(i)].metric;
  }
  return b;
}

Eigen::RowVectorXd RbfDeformer::basisRow(const Eigen::RowVector3d& x) const {
  const int k = basis_.size(), p = polynomialTerms(options_.polynomialDegree);
  Eigen::RowVectorXd row(k + p);
  for (int i = 0; i < k; ++i) row[i] = basis_.phi(i, x);
  if (p >= 1) row[k] = 1.0;
  if (p == 4) row.segment<3>(k + 1) = x;
  return row;
}

RbfDeformer::RbfDeformer(const Positions& rest, const RbfBasis& basis, const RbfOptions& options)
    : basis_(basis), options_(options) {
  const int k = basis_.size(), p = polynomialTerms(options_.polynomialDegree);
  if (k == 0) throw std::invalid_argument("RbfDeformer: no centres");
  if (int(basis_.sigma.size()) != k || (!basis_.metric.empty() && int(basis_.metric.size()) != k))
    throw std::invalid_argument("RbfDeformer: one width (and metric) per centre expected");
  for (double s : basis_.sigma)
    if (!(s > 0) || !std::isfinite(s)) throw std::invalid_argument("RbfDeformer: every width must be positive and finite");

  // Eq. 11 with the side conditions Σ A_i P(x_i) = 0 of the polynomial term.
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(k + p, k + p);
  for (int j = 0; j < k; ++j) m.row(j) = basisRow(basis_.centres.row(j));
  for (int j = 0; j < k; ++j)
    for (int t = 0; t < p; ++t) m(k + t, j) = m(j, k + t);

  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  const auto& sv = svd.singularValues();
  cond_ = sv[sv.size() - 1] > 0 ? sv[0] / sv[sv.size() - 1] : std::numeric_limits<double>::infinity();
  if (!(cond_ <= options_.conditionLimit)) throw RbfConditionError(cond_, options_.conditionLimit);

  minvLeft_ = Eigen::FullPivLU<Eigen::MatrixXd>(m).inverse().leftCols(k);

  const int n = int(rest.rows());
  weights_.resize(n, k);
  restF_ = rest.cast<float>();
  for (int v = 0; v < n; ++v) weights_.row(v) = (basisRow(rest.row(v)) * minvLeft_).cast<float>();
}

void RbfDeformer::deform(const FeatureDisplacementsF& d, PositionsF& out) const {
  if (d.rows() != featureCount()) throw std::invalid_argument("RbfDeformer::deform: one displacement per feature point expected");
  out = restF_;                      // no allocation when out already has the size
  out.noalias() += weights_ * d;     // the per-frame work: (N×K)·(K×3)
}

Positions RbfDeformer::deform(const FeatureDisplacements& d) const {
  PositionsF out;
  deform(FeatureDisplacementsF(d.cast<float>()), out);
  return out.cast<double>();
}

Positions RbfDeformer::displacementAt(const Positions& points, const FeatureDisplacements& d) const {
  if (d.rows() != featureCount()) throw std::invalid_argument("RbfDeformer::displacementAt: one displacement per feature point expected");
  Positions out(points.rows(), 3);
  const Eigen::MatrixXd coeff = minvLeft_ * d;  // [A; c]
  for (int i = 0; i < points.rows(); ++i) out.row(i) = basisRow(points.row(i)) * coeff;
  return out;
}

}  // namespace fc
