#pragma once
// How far one feature point's pull reaches across the face, from the RBF weights: the
// warning the Widths dock shows when a width makes, say, an eyebrow move the chin.
#include "core/rig/rbf_deformer.h"
#include "core/rig/rig.h"

#include <vector>

namespace fc::ui {

struct ClusterReach {
  int cluster = -1;
  double reach = 0;   // farthest vertex moving ≥ kReachWeight with the point, over the mesh's bounding-box diagonal
  int farVertex = -1;
};

// A vertex "moves with" a point when its weight is at least this (a fifth of the point's motion).
constexpr double kReachWeight = 0.2;
// Beyond this share of the mesh diagonal the pull is no longer local (the default avatar's
// widest default cluster reaches ≈ 0.2; an eyebrow → chin pull is ≈ 0.5).
constexpr double kReachWarning = 0.35;

// Reach of every cluster, in cluster order. Cost: one pass over N × K weights.
std::vector<ClusterReach> clusterReach(const RbfDeformer& deformer, const Rig& rig);

}  // namespace fc::ui
