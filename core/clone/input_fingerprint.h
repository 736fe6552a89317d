#pragma once
// What a `clone --resume` must find unchanged besides its options: the video (or image
// folder), the rig file and the rig's mesh. Options name these files; the fingerprints say
// whether they are still the same files, so a rig re-saved or a video re-encoded under the
// same name is not silently continued from frames made with the old one.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace fc {

// A file: size, modification time and a hash (FNV-1a, 64 bit) of its first `headBytes`
// (all of it when it is shorter; 0 = the whole file, for rigs whose content is what matters).
// A folder: its regular files' names, sizes and modification times, hashed. Missing: {"missing": true}.
nlohmann::json fileFingerprint(const std::filesystem::path& path, std::uintmax_t headBytes = 1 << 20);

// The first of `before`'s entries that `now` differs in, as "<key> <path>", or empty when
// every entry is the same: for a message that names what changed.
std::string firstChangedInput(const nlohmann::json& before, const nlohmann::json& now);

}  // namespace fc
