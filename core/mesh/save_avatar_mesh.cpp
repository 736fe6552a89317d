#include "core/mesh/save_avatar_mesh.h"

#include "core/mesh/load_avatar_mesh.h"

#include "core/mesh/atomic_file.h"

#include <stdexcept>

namespace fc {

void saveAvatarMesh(const AvatarMesh& mesh, const std::filesystem::path& path) {
  const std::string ext = supportedMeshExtension(path);
  if (ext.empty())
    throw MeshError(MeshErrorCode::UnknownFormat, path, "supported: .obj .ply .off .stl .om");

  OpenMesh::IO::Options opt;
  if (mesh.hasTexCoords && ext != ".stl" && ext != ".off") opt += OpenMesh::IO::Options::VertexTexCoord;
  try {
    // OpenMesh writes by file name; the temporary keeps the extension it picks its writer from.
    writeAtomically(path, [&](const std::filesystem::path& tmp) {
      if (!OpenMesh::IO::write_mesh(mesh.mesh, tmp.string(), opt)) throw std::runtime_error("writer failed");
    });
  } catch (const AtomicWriteError& e) {
    throw MeshError(MeshErrorCode::WriteFailed, path, e.reason());
  }
}

}  // namespace fc
