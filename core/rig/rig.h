#pragma once
// The rig (paper §3.1): which mesh vertex each feature point drives, the K-means clusters of
// the mesh around those points, the Gaussian width of every cluster with the rule that made
// it, manual width overrides, and the RBF options. A plain value type: the studio keeps a
// stack of copies for undo, so the only large member (the per-vertex labels) is shared
// copy-on-write and a copy costs a few small vectors.

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fc {

// How a cluster's width σ_k (eq. 10) is chosen. The three Mahalanobis entries are the three
// readings of eq. 12 (see docs/width-rules.md for the measurements that decide between them).
enum class WidthRule {
  Mahalanobis,             // literal eq. 12: σ_k = max_x d_M(x, x_k), a unit-less number used as a length
  MahalanobisLength,       // same furthest point, σ_k = its Euclidean distance ‖x_far − x_k‖ (a length)
  MahalanobisAnisotropic,  // Φ_k(x) = exp(−d_M(x,x_k)²/(2σ_k²)) with σ_k = max d_M (unit-less in, unit-less out)
  Constant,                // "experimental": one hand-tuned σ for every centre
  AverageDistance,         // [21]: mean distance between the feature points
  Distribution,            // [22]: spread (RMS distance to their centroid) of the feature points
  Manual,                  // a per-cluster value typed by the user (only ever the rule of an override)
};

const char* widthRuleName(WidthRule rule);                      // "mahalanobis", "mahalanobis-length", ...
std::optional<WidthRule> parseWidthRule(const std::string& name);  // inverse of widthRuleName
const std::vector<WidthRule>& computedWidthRules();             // every rule except Manual

// Feature point → mesh vertex. `feature` indexes extendedFeaturePoints() (core/features).
struct Correspondence {
  int feature = -1;
  int vertex = -1;
  bool operator==(const Correspondence& o) const { return feature == o.feature && vertex == o.vertex; }
};

// K-means over the mesh vertices, seeded at the feature points (cluster k ↔ correspondence k).
struct KMeansOptions {
  int maxIterations = 30;
  double tolerance = 1e-4;        // stop when no centre moved more than tolerance × mesh diagonal
  bool pinCentres = false;        // true: centres stay on the feature points (one nearest-point pass)
  double influenceRadius = 0.0;   // vertices further than this from every feature point get label -1; 0 = no limit
  std::uint64_t seed = 1;         // picks the vertex sample the centres are fitted on (see sampleSize)
  int sampleSize = 20000;         // fit centres on this many random vertices, then label all; 0 = use all
  bool operator==(const KMeansOptions& o) const;
};

struct WidthOptions {
  double constantSigma = 20.0;    // σ of the Constant rule, in mesh units (≈ mm for the default avatar)
  double eigenFloor = 1e-6;       // covariance eigenvalues are floored at eigenFloor × the largest one
  bool operator==(const WidthOptions& o) const {
    return constantSigma == o.constantSigma && eigenFloor == o.eigenFloor;
  }
};

struct ClusterWidth {
  double sigma = 0.0;
  WidthRule rule = WidthRule::MahalanobisLength;
  // The quadratic form of the distance inside the Gaussian: r² = (x−x_k)ᵀ metric (x−x_k).
  // Identity (Euclidean) except for MahalanobisAnisotropic, where it is S_k⁻¹.
  Eigen::Matrix3d metric = Eigen::Matrix3d::Identity();
  bool operator==(const ClusterWidth& o) const { return sigma == o.sigma && rule == o.rule && metric == o.metric; }
};

struct RbfOptions {
  int polynomialDegree = -1;      // -1: none, 0: constant, 1: affine term P_m of eq. 8
  double conditionLimit = 1e10;   // reject the N×N system when its 2-norm condition number exceeds this
  bool operator==(const RbfOptions& o) const {
    return polynomialDegree == o.polynomialDegree && conditionLimit == o.conditionLimit;
  }
};

struct MeshReference {
  std::string path;               // as written in the rig file (relative to the rig file's folder, or absolute)
  std::string hash;               // meshHash() of the rest mesh
  int vertexCount = 0;
  // Where the mesh was, absolute, when the rig was saved (optional "absolute_path"): found
  // again when the rig file alone is moved, while `path` finds it when both move together.
  std::string absolutePath;
  bool operator==(const MeshReference& o) const {
    return path == o.path && absolutePath == o.absolutePath && hash == o.hash && vertexCount == o.vertexCount;
  }
};

struct Rig {
  static constexpr int kFormatVersion = 1;

  MeshReference mesh;
  std::vector<Correspondence> correspondences;  // RBF centre k = correspondence k = cluster k
  KMeansOptions clustering;
  WidthRule widthRule = WidthRule::MahalanobisLength;
  WidthOptions widthOptions;
  std::vector<ClusterWidth> widths;             // one per correspondence, as computed by widthRule
  std::map<int, double> overrides;              // cluster → σ typed by the user; wins over widths[k]
  RbfOptions rbf;

  // Per-vertex cluster label (index into correspondences, -1 = outside every region of influence).
  const std::vector<int>& labels() const;
  void setLabels(std::vector<int> labels);

  // σ the RBF uses for cluster k: the override if any, else widths[k].sigma.
  double effectiveSigma(int k) const;
  // Rule behind effectiveSigma(k): Manual when overridden.
  WidthRule effectiveRule(int k) const;
  int featureCount() const { return int(correspondences.size()); }

  bool operator==(const Rig& o) const;
  bool operator!=(const Rig& o) const { return !(*this == o); }

 private:
  std::shared_ptr<const std::vector<int>> labels_;
};

}  // namespace fc
