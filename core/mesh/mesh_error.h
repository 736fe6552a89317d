#pragma once
// Typed mesh I/O errors: callers (CLI, studio) switch on the code to word their
// message; what() already names the file and the problem for logs.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace fc {

enum class MeshErrorCode {
  FileNotFound,          // path does not exist or is not a regular file
  UnknownFormat,         // extension none of OpenMesh's readers handles
  ReadFailed,            // a reader rejected the content (truncated, garbage)
  NoFaces,               // parsed, but nothing to draw or deform
  NonFiniteCoordinates,  // NaN or Inf in a vertex position
  WriteFailed,           // could not write (or atomically replace) the output
};

const char* toString(MeshErrorCode code);

class MeshError : public std::runtime_error {
 public:
  MeshError(MeshErrorCode code, const std::filesystem::path& path, const std::string& detail);
  MeshErrorCode code() const { return code_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  MeshErrorCode code_;
  std::filesystem::path path_;
};

}  // namespace fc
