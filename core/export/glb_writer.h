#pragma once
// A take as a glTF 2.0 binary (.glb), written with tinygltf (Debian libtinygltf-dev): the rest
// avatar (positions, UVs, its texture embedded), one morph target per moving part of each
// rig centre's displacement (morph_targets.h: their weighted sum is the studio's RBF
// deformation), a "weights" animation channel with the take's per-frame weights, and the
// head's rigid motion as translation + rotation channels of the avatar's node, keyed at the
// take's own frame times (from 0). Target names are in mesh.extras.targetNames, which
// Blender's importer turns into shape-key names. glTF's frame (+Y up, +Z toward the viewer,
// metres by convention) is the mesh frame as is; units stay mesh units.
#include "core/export/take.h"
#include "core/mesh/avatar_mesh.h"
#include "core/rig/rbf_deformer.h"

#include <filesystem>
#include <string>
#include <vector>

namespace fc {

// Atomic (temporary + rename). Throws std::runtime_error (bad take) or AtomicWriteError.
void writeTakeGlb(const Take& take, const AvatarMesh& mesh, const RbfDeformer& deformer,
                  const std::vector<std::string>& centreNames, const std::filesystem::path& path);

}  // namespace fc
