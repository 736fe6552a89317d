#include "core/rig/rbf_deformer.h"

#include "core/rig/rig_error.h"

#include <Eigen/LU>
#include <Eigen/SVD>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include <cmath>
#include <cstdlib>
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
  vertexCount_ = n;
  restF_ = rest.cast<float>();
  const size_t blocks = (size_t(n) + kBlock - 1) / kBlock;
  blocked_.assign(blocks * size_t(k) * kBlock, 0.0f);
  weights_.resize(n, k);
  for (int v = 0; v < n; ++v) {
    const Eigen::RowVectorXd w = basisRow(rest.row(v)) * minvLeft_;
    weights_.row(v) = w.cast<float>();
    for (int f = 0; f < k; ++f)
      blocked_[(size_t(v / kBlock) * size_t(k) + size_t(f)) * kBlock + size_t(v % kBlock)] = float(w[f]);
  }
}

namespace {

// out[v] = rest[v] + Σ_f W[v,f]·d[f] over blocks of 8 vertices: the portable version.
void deformKernelPortable(const float* blocked, const float* rest, const float* d, int n, int k, float* out) {
  constexpr int B = 8;
  const int blocks = (n + B - 1) / B;
  for (int b = 0; b < blocks; ++b) {
    float a[3][B] = {};
    const float* w = blocked + size_t(b) * size_t(k) * B;
    for (int f = 0; f < k; ++f)
      for (int c = 0; c < 3; ++c)
        for (int j = 0; j < B; ++j) a[c][j] += w[f * B + j] * d[3 * f + c];
    const int v0 = b * B, count = n - v0 < B ? n - v0 : B;
    for (int j = 0; j < count; ++j)
      for (int c = 0; c < 3; ++c) out[size_t(v0 + j) * 3 + size_t(c)] = rest[size_t(v0 + j) * 3 + size_t(c)] + a[c][j];
  }
}

#if defined(__x86_64__) || defined(__i386__)
// The same with AVX2 + FMA intrinsics (GCC's auto-vectoriser spilled the accumulators):
// per block and feature, one 8-wide load of W and three FMAs with the broadcast displacement.
__attribute__((target("avx2,fma"))) void deformKernelAvx2(const float* blocked, const float* rest, const float* d,
                                                          int n, int k, float* out) {
  constexpr int B = 8;
  const int full = n / B;
  alignas(32) float t[3][B];
  for (int b = 0; b < (n + B - 1) / B; ++b) {
    __m256 ax = _mm256_setzero_ps(), ay = _mm256_setzero_ps(), az = _mm256_setzero_ps();
    const float* w = blocked + size_t(b) * size_t(k) * B;
    for (int f = 0; f < k; ++f) {
      const __m256 wf = _mm256_loadu_ps(w + f * B);
      ax = _mm256_fmadd_ps(wf, _mm256_set1_ps(d[3 * f]), ax);
      ay = _mm256_fmadd_ps(wf, _mm256_set1_ps(d[3 * f + 1]), ay);
      az = _mm256_fmadd_ps(wf, _mm256_set1_ps(d[3 * f + 2]), az);
    }
    _mm256_store_ps(t[0], ax);
    _mm256_store_ps(t[1], ay);
    _mm256_store_ps(t[2], az);
    const size_t v0 = size_t(b) * B;
    const int count = b < full ? B : n - int(v0);
    const float* r = rest + v0 * 3;
    float* o = out + v0 * 3;
    for (int j = 0; j < count; ++j) {
      o[3 * j] = r[3 * j] + t[0][j];
      o[3 * j + 1] = r[3 * j + 1] + t[1][j];
      o[3 * j + 2] = r[3 * j + 2] + t[2][j];
    }
  }
}

bool haveAvx2Fma() {
  static const bool yes = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                          !std::getenv("FC_RIG_PORTABLE_KERNEL");
  return yes;
}
#endif

void deformKernel(const float* blocked, const float* rest, const float* d, int n, int k, float* out) {
#if defined(__x86_64__) || defined(__i386__)
  if (haveAvx2Fma()) return deformKernelAvx2(blocked, rest, d, n, k, out);
#endif
  deformKernelPortable(blocked, rest, d, n, k, out);
}

}  // namespace

void RbfDeformer::deform(const FeatureDisplacementsF& d, PositionsF& out) const {
  if (d.rows() != featureCount()) throw std::invalid_argument("RbfDeformer::deform: one displacement per feature point expected");
  if (out.rows() != vertexCount_) out.resize(vertexCount_, 3);
  deformKernel(blocked_.data(), restF_.data(), d.data(), vertexCount_, featureCount(), out.data());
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
