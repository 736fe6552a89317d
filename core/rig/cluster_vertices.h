#pragma once
#include "core/mesh/avatar_mesh.h"
#include "core/rig/rig.h"

#include <atomic>
#include <functional>
#include <vector>

namespace fc {

struct ClusterResult {
  std::vector<int> labels;   // per vertex: cluster k (= feature k), or -1 outside every region of influence
  Positions centres;         // K×3 final centres (the seeds themselves when pinned)
  int iterations = 0;
  bool converged = false;
  bool cancelled = false;    // the cancel flag was seen: labels is empty
};

// Progress in [0,1]; called from the calling thread between iterations.
using ProgressFn = std::function<void(double fraction)>;

// K-means of the mesh vertices (paper §3.1, Fig. 3) with cluster k seeded at feature point k.
//   vertices: N×3 (rows are points)      seeds: K×3 (the feature points' rest positions)
// Hand-written Lloyd iterations rather than cv::kmeans because (a) cluster k must stay tied
// to feature point k (cv::kmeans can keep initial labels but gives no way to pin centres),
// (b) the studio needs a progress callback and a cancel flag on 100k-vertex meshes, and
// (c) centres are fitted on a seeded random sample (options.sampleSize) to bound the cost,
// then every vertex gets the label of its nearest final centre. Vertices further than
// options.influenceRadius from every seed are left out (-1) and never move a centre.
ClusterResult clusterVertices(const Positions& vertices, const Positions& seeds, const KMeansOptions& options = {},
                              const ProgressFn& progress = {}, const std::atomic<bool>* cancel = nullptr);

}  // namespace fc
