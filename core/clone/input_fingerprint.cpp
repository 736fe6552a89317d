#include "core/clone/input_fingerprint.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <vector>

namespace fc {
namespace {

namespace fs = std::filesystem;

// FNV-1a: a few lines, stable across compilers and builds (std::hash is neither promised),
// and fast enough for a megabyte per resume. Not a defence against tampering, only change.
struct Fnv1a {
  std::uint64_t h = 1469598103934665603ull;
  void add(const char* p, size_t n) {
    for (size_t i = 0; i < n; ++i) {
      h ^= static_cast<unsigned char>(p[i]);
      h *= 1099511628211ull;
    }
  }
  void add(const std::string& s) { add(s.data(), s.size() + 1); }  // with the terminator: "ab"+"c" ≠ "a"+"bc"
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
  }
};

long long mtimeNs(const fs::path& p) {
  std::error_code ec;
  const auto t = fs::last_write_time(p, ec);
  return ec ? 0 : static_cast<long long>(t.time_since_epoch().count());
}

}  // namespace

nlohmann::json fileFingerprint(const fs::path& path, std::uintmax_t headBytes) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    std::vector<std::string> rows;
    for (const auto& e : fs::directory_iterator(path, ec))
      if (e.is_regular_file(ec))
        rows.push_back(e.path().filename().string() + "/" + std::to_string(e.file_size(ec)) + "/" +
                       std::to_string(mtimeNs(e.path())));
    std::sort(rows.begin(), rows.end());  // directory order is the filesystem's, not the folder's
    Fnv1a f;
    for (const auto& r : rows) f.add(r);
    return {{"path", path.string()}, {"files", rows.size()}, {"fnv1a", f.hex()}};
  }
  if (!fs::is_regular_file(path, ec)) return {{"path", path.string()}, {"missing", true}};
  const std::uintmax_t size = fs::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  Fnv1a f;
  std::vector<char> buf(1 << 16);
  std::uintmax_t left = headBytes == 0 ? size : std::min(size, headBytes);
  while (left > 0 && in) {
    in.read(buf.data(), std::streamsize(std::min<std::uintmax_t>(left, buf.size())));
    const auto got = size_t(in.gcount());
    if (got == 0) break;
    f.add(buf.data(), got);
    left -= got;
  }
  return {{"path", path.string()}, {"size", size}, {"mtime_ns", mtimeNs(path)}, {"fnv1a", f.hex()}};
}

std::string firstChangedInput(const nlohmann::json& before, const nlohmann::json& now) {
  if (!before.is_object()) return {};
  for (const auto& [key, value] : before.items()) {
    if (now.contains(key) && now.at(key) == value) continue;
    return key + " " + value.value("path", std::string());
  }
  for (const auto& [key, value] : now.items())
    if (!before.contains(key)) return key + " " + value.value("path", std::string());
  return {};
}

}  // namespace fc
