#include "core/mesh/save_avatar_mesh.h"

#include "core/mesh/load_avatar_mesh.h"

#include <algorithm>
#include <random>

namespace fc {

void saveAvatarMesh(const AvatarMesh& mesh, const std::filesystem::path& path) {
  const std::string ext = supportedMeshExtension(path);
  if (ext.empty())
    throw MeshError(MeshErrorCode::UnknownFormat, path, "supported: .obj .ply .off .stl .om");

  // Temporary name keeps the extension: OpenMesh picks its writer from it.
  std::random_device rd;
  const auto tmp = path.parent_path() / (".tmp-" + std::to_string(rd()) + "-" + path.filename().string());
  OpenMesh::IO::Options opt;
  if (mesh.hasTexCoords && ext != ".stl" && ext != ".off") opt += OpenMesh::IO::Options::VertexTexCoord;
  bool ok = false;
  try {
    ok = OpenMesh::IO::write_mesh(mesh.mesh, tmp.string(), opt);
  } catch (const std::exception& e) {
    ok = false;
  }
  std::error_code ec;
  if (!ok) {
    std::filesystem::remove(tmp, ec);
    throw MeshError(MeshErrorCode::WriteFailed, path, "writer failed");
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw MeshError(MeshErrorCode::WriteFailed, path, ec.message());
  }
}

}  // namespace fc
