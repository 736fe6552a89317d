#include "ui/studio/width_reach.h"

#include <algorithm>
#include <cmath>

namespace fc::ui {

std::vector<ClusterReach> clusterReach(const RbfDeformer& d, const Rig& rig) {
  const PositionsF& rest = d.restF();
  const RbfWeightsF& w = d.weights();
  const int n = int(rest.rows());
  const int k = std::min(rig.featureCount(), int(w.cols()));
  std::vector<ClusterReach> out(size_t(std::max(k, 0)));
  if (n == 0 || k <= 0 || w.rows() != n) return out;
  const Eigen::Vector3f lo = rest.colwise().minCoeff().transpose(), hi = rest.colwise().maxCoeff().transpose();
  const double diag = std::max(1e-12, double((hi - lo).norm()));
  std::vector<float> best(size_t(k), 0.f);
  for (int c = 0; c < k; ++c) out[size_t(c)].cluster = c;
  // One pass over the rows (the weights are row-major): N × K, cache-friendly.
  for (int v = 0; v < n; ++v) {
    const Eigen::RowVector3f q = rest.row(v);
    for (int c = 0; c < k; ++c) {
      if (std::abs(w(v, c)) < kReachWeight) continue;
      const int centre = rig.correspondences[size_t(c)].vertex;
      if (centre < 0 || centre >= n) continue;
      const float dist = (q - rest.row(centre)).squaredNorm();
      if (dist > best[size_t(c)]) best[size_t(c)] = dist, out[size_t(c)].farVertex = v;
    }
  }
  for (int c = 0; c < k; ++c) out[size_t(c)].reach = std::sqrt(double(best[size_t(c)])) / diag;
  return out;
}

}  // namespace fc::ui
