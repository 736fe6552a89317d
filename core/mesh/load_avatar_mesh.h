#pragma once
#include "core/mesh/avatar_mesh.h"
#include "core/mesh/mesh_error.h"

#include <string>
#include <vector>

namespace fc {

// Load OBJ (with its MTL diffuse texture), PLY, OFF, STL or OM through OpenMesh's readers.
// Throws MeshError with a code for every failure; never returns a mesh without faces or
// with non-finite coordinates. Normals are always (re)computed.
AvatarMesh loadAvatarMesh(const std::filesystem::path& path);

// Extensions (lower case, with the dot) loadAvatarMesh accepts.
const std::vector<std::string>& supportedMeshExtensions();

// The path's extension in lower case ("face.OBJ" → ".obj") when it is one of them, else "".
// The one check loading, saving and the studio's file handling share.
std::string supportedMeshExtension(const std::filesystem::path& path);

}  // namespace fc
