#include "core/rig/cluster_vertices.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

namespace fc {
namespace {

// Index of the nearest row of `centres` to point p (squared distance in *d2).
inline int nearest(const Eigen::RowVector3d& p, const Positions& centres, double* d2) {
  int best = -1;
  double bd = std::numeric_limits<double>::infinity();
  for (int k = 0; k < centres.rows(); ++k) {
    const double d = (centres.row(k) - p).squaredNorm();
    if (d < bd) {
      bd = d;
      best = k;
    }
  }
  *d2 = bd;
  return best;
}

bool cancelled(const std::atomic<bool>* cancel) { return cancel && cancel->load(std::memory_order_relaxed); }

}  // namespace

ClusterResult clusterVertices(const Positions& vertices, const Positions& seeds, const KMeansOptions& opt,
                              const ProgressFn& progress, const std::atomic<bool>* cancel) {
  const int n = int(vertices.rows()), k = int(seeds.rows());
  if (k == 0) throw std::invalid_argument("clusterVertices: no seeds");
  ClusterResult r;
  r.centres = seeds;

  // Region of influence: fixed by the feature points, not by the moving centres.
  std::vector<int> inRegion;
  inRegion.reserve(n);
  const double r2 = opt.influenceRadius > 0 ? opt.influenceRadius * opt.influenceRadius
                                             : std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    double d2;
    nearest(vertices.row(i), seeds, &d2);
    if (d2 <= r2) inRegion.push_back(i);
  }

  if (!opt.pinCentres && !inRegion.empty()) {
    std::vector<int> sample = inRegion;
    if (opt.sampleSize > 0 && int(sample.size()) > opt.sampleSize) {
      std::mt19937_64 rng(opt.seed);
      // Partial Fisher-Yates: the first sampleSize entries become a uniform random subset.
      for (int i = 0; i < opt.sampleSize; ++i) {
        std::uniform_int_distribution<size_t> pick(size_t(i), sample.size() - 1);
        std::swap(sample[size_t(i)], sample[pick(rng)]);
      }
      sample.resize(size_t(opt.sampleSize));
    }
    double diag = 0;
    {
      Eigen::RowVector3d lo = vertices.colwise().minCoeff(), hi = vertices.colwise().maxCoeff();
      diag = (hi - lo).norm();
    }
    const double tol = opt.tolerance * (diag > 0 ? diag : 1.0);
    Positions sums(k, 3);
    std::vector<int> counts(static_cast<size_t>(k), 0);
    for (int it = 0; it < opt.maxIterations; ++it) {
      if (cancelled(cancel)) {
        r.cancelled = true;
        return r;
      }
      sums.setZero();
      std::fill(counts.begin(), counts.end(), 0);
      for (int i : sample) {
        double d2;
        const int c = nearest(vertices.row(i), r.centres, &d2);
        sums.row(c) += vertices.row(i);
        ++counts[size_t(c)];
      }
      double shift = 0;
      for (int c = 0; c < k; ++c) {
        if (counts[size_t(c)] == 0) continue;  // an empty cluster keeps its centre (its feature point's side)
        const Eigen::RowVector3d m = sums.row(c) / double(counts[size_t(c)]);
        shift = std::max(shift, (m - r.centres.row(c)).norm());
        r.centres.row(c) = m;
      }
      r.iterations = it + 1;
      if (progress) progress(0.9 * double(it + 1) / double(opt.maxIterations));
      if (shift <= tol) {
        r.converged = true;
        break;
      }
    }
  } else {
    r.converged = true;
  }

  if (cancelled(cancel)) {
    r.cancelled = true;
    return r;
  }
  r.labels.assign(size_t(n), -1);
  for (int i : inRegion) {
    double d2;
    r.labels[size_t(i)] = nearest(vertices.row(i), r.centres, &d2);
  }
  if (progress) progress(1.0);
  return r;
}

}  // namespace fc
