#pragma once
// The Gaussian-RBF deformation as glTF morph targets. The deformed avatar is
//     p(v) = rest(v) + Σ_k W(v,k)·d_k        (core/rig/rbf_deformer.h, W: N×K, d_k ∈ R³)
// which is linear in the 3K numbers d_k,a (centre k, axis a). Each of them is split into its
// positive and negative part, d = d⁺ − d⁻, and each part gets one target whose offsets are
// ±W(:,k)·e_a·s scaled by the largest value s that part takes in the take, so every weight
// d^±/s lies in [0, 1] — the range Blender's shape keys hold by default (its glTF importer
// widens a key's range only from the first keyframe). Σ weight·offset then equals W·d exactly
// (up to float rounding). Parts that are zero throughout the take get no target.
#include "core/export/take.h"
#include "core/rig/rbf_deformer.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace fc {

struct MorphTarget {
  std::string name;  // "<feature>_<axis><sign>", e.g. "mouth_corner_left_y+"
  int centre = 0;    // k
  int axis = 0;      // 0 x, 1 y, 2 z
  float sign = 1;    // +1: the positive part of d_k,a, −1: the negative part
  float scale = 1;   // s: the part's largest value in the take (mesh units)
};

struct MorphTargetSet {
  std::vector<MorphTarget> targets;
  Eigen::MatrixXf weights;  // frames × targets, each in [0, 1]

  // Vertex offsets of target t (N×3, mesh units): sign·scale·W(:,k) on its axis.
  PositionsF offsets(const RbfDeformer& deformer, int t) const;
};

// centreNames: one per rig centre (k), used in the target names.
MorphTargetSet morphTargetsFor(const Take& take, const std::vector<std::string>& centreNames);

}  // namespace fc
