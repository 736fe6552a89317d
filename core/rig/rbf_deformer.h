#pragma once
// Gaussian RBF deformation (paper eq. 8–11). The N×N system depends only on the rest
// positions of the centres and their widths, so everything except the feature displacements
// is solved once: with M the (K+p)×(K+p) matrix of eq. 11 (plus the polynomial side
// conditions) and [Φ(v) P(v)] the basis row of vertex v,
//     d(v) = [Φ(v) P(v)] · M⁻¹ · [D; 0]  =  W(v) · D,   W = ([Φ P] M⁻¹)[:, :K]   (N_v×K)
// and one frame is the product W·D ((N_v×K)·(K×3)), done in float because a frame is
// memory-bound on W (4 bytes × N_v × K) and float halves that; the weights are computed in
// double first. W is stored in blocks of 8 vertices (for each block, K runs of 8 weights) so
// the frame kernel is 8-wide multiply-adds with the displacement broadcast; see deform().

#include "core/mesh/avatar_mesh.h"
#include "core/rig/rig.h"

#include <Eigen/Core>
#include <vector>

namespace fc {

using FeatureDisplacements = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;   // K×3
using FeatureDisplacementsF = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;   // K×3
using PositionsF = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;              // N×3
using RbfWeightsF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;  // N×K

// The K Gaussian basis functions: Φ_i(x) = exp(−r_i(x)²/(2σ_i²)), r_i(x)² = (x−c_i)ᵀ M_i (x−c_i),
// with M_i the identity except for the anisotropic Mahalanobis reading.
struct RbfBasis {
  Positions centres;                  // K×3
  std::vector<double> sigma;          // K, all > 0
  std::vector<Eigen::Matrix3d> metric;  // K, or empty for all-Euclidean

  int size() const { return int(centres.rows()); }
  double phi(int i, const Eigen::RowVector3d& x) const;
};

// The basis a rig defines on its rest mesh: centres at the correspondence vertices, the
// rig's effective widths (overrides included) and metrics.
RbfBasis rigBasis(const Rig& rig, const Positions& rest);

class RbfDeformer {
 public:
  RbfDeformer() = default;
  // Solves eq. 11 once and precomputes W for every row of `rest` (N×3). Throws
  // RbfConditionError when cond₂(M) > options.conditionLimit, std::invalid_argument for
  // a non-positive width or an unknown polynomial degree.
  RbfDeformer(const Positions& rest, const RbfBasis& basis, const RbfOptions& options = {});

  int vertexCount() const { return vertexCount_; }
  int featureCount() const { return basis_.size(); }
  double conditionNumber() const { return cond_; }
  // W as an N×K matrix (row v = vertex v's weight per feature point: the studio's influence
  // heat map). Kept beside the blocked copy the frame kernel reads: 4·N·K more bytes.
  const RbfWeightsF& weights() const { return weights_; }
  const PositionsF& restF() const { return restF_; }

  // One frame: out = rest + W·d.   d: K×3 feature displacements   out: N×3 (resized if needed).
  // Hand-written rather than Eigen's product: for an inner dimension of only K and 3
  // output columns Eigen's GEMM ran at a third of the memory bandwidth (bench/rig_bench.cpp,
  // BM_DeformFrameEigen); this kernel has an AVX2+FMA version, used when the CPU has them,
  // and a portable one (FC_RIG_PORTABLE_KERNEL=1 in the environment forces it, for tests).
  void deform(const FeatureDisplacementsF& d, PositionsF& out) const;
  // The same in double, for tools and tests.
  Positions deform(const FeatureDisplacements& d) const;
  // f(x) − x at arbitrary points (P×3), evaluated in double from the same solve.
  Positions displacementAt(const Positions& points, const FeatureDisplacements& d) const;

 private:
  Eigen::RowVectorXd basisRow(const Eigen::RowVector3d& x) const;  // [Φ(x) P(x)]

  RbfBasis basis_;
  RbfOptions options_;
  Eigen::MatrixXd minvLeft_;  // (K+p)×K: the first K columns of M⁻¹
  static constexpr int kBlock = 8;
  std::vector<float> blocked_;  // ceil(N/8) blocks × K × 8 weights, zero-padded
  RbfWeightsF weights_;         // the same, N×K row-major
  int vertexCount_ = 0;
  PositionsF restF_;
  double cond_ = 0;
};

}  // namespace fc
