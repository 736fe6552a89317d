#include "core/clone/atomic_write.h"

#include <cctype>

namespace fc {

namespace {

// ".tmp-<digits>-<name>" as writeFileAtomically and saveAvatarMesh name their temporaries, for
// a <name> a clone run writes. Nothing else: --out may be a folder with the user's own files.
bool isCloneTemporary(const std::string& name) {
  const std::string prefix = ".tmp-";
  if (name.rfind(prefix, 0) != 0) return false;
  size_t i = prefix.size();
  const size_t digits = i;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
  if (i == digits || i >= name.size() || name[i] != '-') return false;
  const std::string target = name.substr(i + 1);
  return target.rfind("frame_", 0) == 0 || target.rfind("anim.", 0) == 0 || target == "progress.json";
}

}  // namespace

int removeStaleTemporaries(const std::filesystem::path& dir) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (isCloneTemporary(e.path().filename().string()) && e.is_regular_file() && std::filesystem::remove(e.path(), ec))
      ++n;
  }
  return n;
}

}  // namespace fc
