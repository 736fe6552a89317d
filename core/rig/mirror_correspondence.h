#pragma once
#include "core/mesh/avatar_mesh.h"
#include "core/rig/rig.h"
#include "core/rig/symmetry_plane.h"

namespace fc {

// The vertex nearest to the reflection of `vertex` across the plane.   rest: N×3
int mirrorVertex(const Positions& rest, const SymmetryPlane& plane, int vertex);

// The correspondence the studio proposes for the mirror feature point of c (left ↔ right;
// a midline point maps to itself): FeaturePointDef::mirror, and the vertex nearest to the
// reflection of c's vertex.   rest: N×3
Correspondence mirrorCorrespondence(const Correspondence& c, const Positions& rest, const SymmetryPlane& plane);

}  // namespace fc
