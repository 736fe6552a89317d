#include "core/mesh/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <random>
#include <unistd.h>

namespace fc {
namespace {

std::string errnoText() { return std::strerror(errno); }

// fsync a file or a folder by path. Folders open read-only; that is enough for fsync on Linux.
void syncPath(const std::filesystem::path& p, bool directory, const std::filesystem::path& target) {
  const int fd = ::open(p.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) throw AtomicWriteError(target, "cannot open " + p.string() + " to sync it: " + errnoText());
  const int rc = ::fsync(fd);
  const std::string err = rc != 0 ? errnoText() : std::string();
  ::close(fd);
  if (rc != 0) throw AtomicWriteError(target, "cannot sync " + p.string() + " to disk: " + err);
}

std::filesystem::path folderOf(const std::filesystem::path& path) {
  const auto dir = path.parent_path();
  return dir.empty() ? std::filesystem::path(".") : dir;
}

}  // namespace

AtomicWriteError::AtomicWriteError(const std::filesystem::path& path, const std::string& what)
    : std::runtime_error(path.string() + ": " + what), path_(path), reason_(what) {}

std::filesystem::path temporaryPathFor(const std::filesystem::path& path) {
  std::random_device rd;
  return path.parent_path() / (".tmp-" + std::to_string(rd()) + "-" + path.filename().string());
}

void commitFile(const std::filesystem::path& tmp, const std::filesystem::path& path) {
  syncPath(tmp, false, path);
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw AtomicWriteError(path, "cannot replace the file: " + ec.message());
  syncPath(folderOf(path), true, path);
}

void writeAtomically(const std::filesystem::path& path, const std::function<void(const std::filesystem::path& tmp)>& write) {
  const auto tmp = temporaryPathFor(path);
  try {
    write(tmp);
    commitFile(tmp, path);
  } catch (const AtomicWriteError&) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw AtomicWriteError(path, e.what());
  }
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
  writeAtomically(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write in " + folderOf(path).string() + " (missing or not writable)");
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.flush();
    if (!out) throw std::runtime_error("write failed (disk full?)");
  });
}

}  // namespace fc
