#pragma once
#include "core/mesh/avatar_mesh.h"
#include "core/rig/rig.h"

#include <vector>

namespace fc {

// One width per feature point (cluster), by the named rule (paper §3.1, eq. 12 and Fig. 2).
//   vertices:        N×3 rest positions (the mesh, or the scattered points of the Fig. 2 test)
//   featureVertices: K row indices into vertices, the centres x_k (cluster k ↔ featureVertices[k])
//   labels:          N cluster labels from clusterVertices (-1 = in no cluster); only the
//                    Mahalanobis rules read them
// Mahalanobis rules: S_k is the covariance of cluster k's points about their mean, with its
// eigenvalues floored at options.eigenFloor × the largest (a cluster on a line or a plane —
// the Fig. 2 baseline, a flat cheek — has a singular S_k). The furthest point is taken over
// the cluster's non-major points. A cluster with fewer than two points, or no non-major
// point, falls back to the AverageDistance value and says so in its rule.
// Manual is not a computed rule: throws std::invalid_argument.
std::vector<ClusterWidth> computeWidths(WidthRule rule, const Positions& vertices,
                                        const std::vector<int>& featureVertices, const std::vector<int>& labels,
                                        const WidthOptions& options = {});

}  // namespace fc
