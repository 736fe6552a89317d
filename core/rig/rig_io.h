#pragma once
// Rig files: versioned JSON, see docs/rig.md for the layout. Reading checks every field's
// type and range (RigError names it: "correspondences[2].vertex"); a file round-trips to an
// equal Rig (doubles are written in the shortest form that reads back bit for bit).

#include "core/mesh/avatar_mesh.h"
#include "core/rig/rig.h"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace fc {

// Keys in the documented order (format and version first).
nlohmann::ordered_json rigToJson(const Rig& rig);
// Throws RigError (field path) for wrong types, missing fields, unknown format or version,
// bad indices and inconsistent sizes (checkRig against the file's own mesh.vertices).
Rig rigFromJson(const nlohmann::json& j);

// Throws RigError with the file name for unreadable files and invalid JSON too.
Rig readRig(const std::filesystem::path& path);
// The file's text: indented, except the per-vertex labels, which go on one line.
std::string rigToText(const Rig& rig);

// Atomic: writes rigToText to a temporary file beside `path`, then renames it over `path`. Throws RigError.
void writeRig(const Rig& rig, const std::filesystem::path& path);

// The mesh file a rig refers to: rig.mesh.path, relative to the rig file's folder unless absolute.
std::filesystem::path resolveRigMeshPath(const Rig& rig, const std::filesystem::path& rigPath);
// rig.mesh.path to store for a rig written to rigPath: relative to its folder, unless the two
// share nothing but the root (then absolute).
std::string rigMeshPathFor(const std::filesystem::path& meshPath, const std::filesystem::path& rigPath);
// Load the rig's mesh and check it is the mesh the rig was made for (RigError "mesh.hash").
AvatarMesh loadRigMesh(const Rig& rig, const std::filesystem::path& rigPath);

}  // namespace fc
