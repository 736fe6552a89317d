#pragma once
// The one way core writes a whole file so that neither a crash nor a power loss can leave it
// torn or empty: the bytes go to a temporary file in the same folder (rename is atomic only
// within one filesystem), the temporary is fsync'ed (else the rename can reach the disk before
// the data and a power loss leaves an empty file under the final name), renamed over the target,
// and the folder is fsync'ed (else the rename itself may be lost). A reader sees the old file or
// the new one. Used by writeRig, saveAvatarMesh and the clone outputs; the studio's own files use
// Qt's QSaveFile (see ui/studio/file_backup.cpp for why).
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace fc {

// What went wrong, with the target's path in the message.
class AtomicWriteError : public std::runtime_error {
 public:
  AtomicWriteError(const std::filesystem::path& path, const std::string& what);
  const std::filesystem::path& path() const { return path_; }
  const std::string& reason() const { return reason_; }  // the message without the path

 private:
  std::filesystem::path path_;
  std::string reason_;
};

// ".tmp-<random>-<name>" beside `path`: same folder, same extension (OpenMesh picks its writer
// from the extension), a fresh name per call so two writers never share one.
std::filesystem::path temporaryPathFor(const std::filesystem::path& path);

// `write` fills the temporary it is given (by name, for writers that open files themselves);
// then it is synced and renamed over `path`. If `write` throws or anything fails, the temporary
// is removed, `path` is left as it was, and AtomicWriteError is thrown (a throw from `write`
// becomes its message).
void writeAtomically(const std::filesystem::path& path, const std::function<void(const std::filesystem::path& tmp)>& write);

// The same for bytes in memory.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

// The last step alone, for a file written elsewhere in the same folder (a log grown over a
// run): sync `tmp`, rename it to `path`, sync the folder.
void commitFile(const std::filesystem::path& tmp, const std::filesystem::path& path);

}  // namespace fc
