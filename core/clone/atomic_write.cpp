#include "core/clone/atomic_write.h"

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

int removeStaleTemporaries(const std::filesystem::path& dir) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const bool temp = name.rfind(".tmp-", 0) == 0 || (name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0);
    if (temp && e.is_regular_file() && std::filesystem::remove(e.path(), ec)) ++n;
  }
  return n;
}

}  // namespace fc
