#pragma once
#include "core/mesh/avatar_mesh.h"

#include <string>

namespace fc {

// Fingerprint of a mesh's rest shape and connectivity, "fnv1a64:<16 hex digits>", stored in
// rig files so a rig is never applied to a different (or edited) mesh. Hand-written because
// std::hash is neither specified nor stable across standard libraries, and the file must be.
// Hashes the vertex count, the float positions bit for bit, and every face's vertex indices.
std::string meshHash(const AvatarMesh& mesh);

}  // namespace fc
