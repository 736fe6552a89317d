#pragma once
// Whole-file writes that a crash or a kill cannot leave half-done: the bytes go to a
// temporary file next to the target, which is then renamed over it (rename is atomic on
// one POSIX filesystem), so a reader sees the old file or the new one, never a torn one.

#include <filesystem>
#include <string>

namespace fc {

// Throws std::runtime_error naming the path if the data cannot be written.
void writeFileAtomically(const std::filesystem::path& path, const std::string& bytes);

// Temporary files a clone run's writes (this one or saveAvatarMesh) leave behind when killed
// mid-write: ".tmp-<digits>-" followed by frame_*, anim.* or progress.json, directly in `dir`;
// no other file of the folder is touched. Returns how many were removed.
int removeStaleTemporaries(const std::filesystem::path& dir);

}  // namespace fc
