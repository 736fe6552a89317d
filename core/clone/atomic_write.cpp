#include "core/clone/atomic_write.h"

#include <cctype>
#include <fstream>
#include <random>
#include <stdexcept>

namespace fc {

void writeFileAtomically(const std::filesystem::path& path, const std::string& bytes) {
  // A random part in the name: two writers of the same file never share a temporary.
  std::random_device rd;
  const auto tmp = path.parent_path() / (".tmp-" + std::to_string(rd()) + "-" + path.filename().string());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("write failed (disk full?): " + path.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot replace " + path.string() + ": " + ec.message());
  }
}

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
