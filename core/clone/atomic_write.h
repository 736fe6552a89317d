#pragma once
// The clean-up side of the clone run's atomic writes. The writes themselves are
// core/mesh/atomic_file.h (temporary, fsync, rename, fsync of the folder), re-exported here.
#include "core/mesh/atomic_file.h"

#include <filesystem>
#include <string>

namespace fc {

// Temporary files a clone run's writes (this one or saveAvatarMesh) leave behind when killed
// mid-write: ".tmp-<digits>-" followed by frame_*, anim.* or progress.json, directly in `dir`;
// no other file of the folder is touched. Returns how many were removed.
int removeStaleTemporaries(const std::filesystem::path& dir);

}  // namespace fc
