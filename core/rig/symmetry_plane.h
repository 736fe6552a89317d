#pragma once
#include "core/mesh/avatar_mesh.h"
#include "core/rig/rig.h"

#include <vector>

namespace fc {

// The face's left/right symmetry plane {x : normal·x = offset}, normal unit length and
// pointing to the subject's left (the side of the "…_left" feature points).
struct SymmetryPlane {
  Eigen::RowVector3d normal{1, 0, 0};
  double offset = 0;
  double signedDistance(const Eigen::RowVector3d& x) const { return normal.dot(x) - offset; }
  Eigen::RowVector3d reflect(const Eigen::RowVector3d& x) const { return x - 2.0 * signedDistance(x) * normal; }
};

// x = mean x of the vertices: right for a mesh modelled facing +Z with the midline on a
// constant x (the default avatar's frame).   rest: N×3
SymmetryPlane meanXSymmetryPlane(const Positions& rest);

// Least-squares plane from the rig's mirror pairs (FeaturePointDef::mirror): the normal is
// the dominant direction of the pair differences p_left − p_right, the offset the mean of
// normal·(pair midpoints and midline points). Falls back to meanXSymmetryPlane when the
// correspondences hold no mirror pair.   rest: N×3
SymmetryPlane fitSymmetryPlane(const Positions& rest, const std::vector<Correspondence>& correspondences);

}  // namespace fc
