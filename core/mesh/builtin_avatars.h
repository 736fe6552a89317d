#pragma once
// Where the avatars that ship with the studio live on disk. Readers (OpenMesh, VTK,
// OpenCV) need real files, so the avatars are files under resources/, not Qt resources.

#include <filesystem>
#include <string>

namespace fc {

// The resources/ folder: $FC_RESOURCE_DIR if set, else ../share/facecloner beside the
// executable if present, else the source tree's resources/ (compiled in).
std::filesystem::path resourceDir();

// "astronaut_face" (the default) or "suzanne" → path of its mesh file.
std::filesystem::path builtinAvatarPath(const std::string& name = "astronaut_face");

}  // namespace fc
