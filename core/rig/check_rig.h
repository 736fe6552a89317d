#pragma once
#include "core/mesh/avatar_mesh.h"
#include "core/rig/rig.h"

namespace fc {

// Structural checks of a rig against a vertex count (indices, sizes, positive widths,
// known features, no duplicates). Throws RigError naming the offending field as in the file.
void checkRig(const Rig& rig, int vertexCount);

// checkRig, and the rig was made for this mesh: vertex count and meshHash must match
// (fields "mesh.vertices", "mesh.hash").
void checkRigMatchesMesh(const Rig& rig, const AvatarMesh& mesh);

}  // namespace fc
