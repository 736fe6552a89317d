#pragma once
#include "core/mesh/avatar_mesh.h"
#include "core/mesh/mesh_error.h"

namespace fc {

// Write the mesh (format from the extension, as loadAvatarMesh) atomically: the data goes
// to a temporary file beside the target, which then replaces it, so a crash never leaves a
// half-written mesh. Texture coordinates are written when the mesh has them. Throws MeshError.
void saveAvatarMesh(const AvatarMesh& mesh, const std::filesystem::path& path);

}  // namespace fc
