#include "core/mesh/mesh_error.h"

namespace fc {

const char* toString(MeshErrorCode code) {
  switch (code) {
    case MeshErrorCode::FileNotFound: return "file not found";
    case MeshErrorCode::UnknownFormat: return "unknown mesh format";
    case MeshErrorCode::ReadFailed: return "could not read mesh";
    case MeshErrorCode::NoFaces: return "mesh has no faces";
    case MeshErrorCode::NonFiniteCoordinates: return "mesh has non-finite coordinates";
    case MeshErrorCode::WriteFailed: return "could not write mesh";
  }
  return "mesh error";
}

MeshError::MeshError(MeshErrorCode code, const std::filesystem::path& path, const std::string& detail)
    : std::runtime_error(path.string() + ": " + toString(code) + (detail.empty() ? "" : " (" + detail + ")")),
      code_(code),
      path_(path) {}

}  // namespace fc
