#include "core/mesh/load_avatar_mesh.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace fc {
namespace {

std::string lowerExtension(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// The diffuse texture of an OBJ: its first `mtllib`, then that file's first `map_Kd`.
// Hand-written because OpenMesh only exposes MTL textures through a face-texture-index
// property keyed by material, and we want the single image a face mask uses even when
// the OBJ has no per-face material indices.
std::filesystem::path objDiffuseTexture(const std::filesystem::path& obj) {
  std::ifstream in(obj);
  std::string line;
  const auto dir = obj.parent_path();
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key != "mtllib") continue;
    std::string name;
    std::getline(ls >> std::ws, name);
    while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
    std::ifstream mtl(dir / name);
    std::string mline;
    while (std::getline(mtl, mline)) {
      std::istringstream ms(mline);
      std::string mkey;
      ms >> mkey;
      if (mkey != "map_Kd") continue;
      std::string tex;
      std::getline(ms >> std::ws, tex);
      while (!tex.empty() && std::isspace(static_cast<unsigned char>(tex.back()))) tex.pop_back();
      const auto texPath = dir / tex;
      if (std::filesystem::is_regular_file(texPath)) return std::filesystem::absolute(texPath);
      return {};
    }
    return {};
  }
  return {};
}

// OpenMesh's text readers stop at a "nan"/"inf" token and drop the vertex, so such a
// file surfaces as "no faces" or a failed read. Look for the token to name the real cause.
bool textHasNonFiniteToken(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string tok;
  for (int n = 0; n < 5'000'000 && (in >> tok); ++n) {
    std::transform(tok.begin(), tok.end(), tok.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (!tok.empty() && (tok[0] == '-' || tok[0] == '+')) tok.erase(0, 1);
    if (tok == "nan" || tok == "inf" || tok == "infinity") return true;
  }
  return false;
}

}  // namespace

const std::vector<std::string>& supportedMeshExtensions() {
  static const std::vector<std::string> exts{".obj", ".ply", ".off", ".stl", ".om"};
  return exts;
}

AvatarMesh loadAvatarMesh(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw MeshError(MeshErrorCode::FileNotFound, path, "");
  const std::string ext = lowerExtension(path);
  const auto& exts = supportedMeshExtensions();
  if (std::find(exts.begin(), exts.end(), ext) == exts.end())
    throw MeshError(MeshErrorCode::UnknownFormat, path, "supported: .obj .ply .off .stl .om");
  if (std::filesystem::file_size(path, ec) == 0)
    throw MeshError(MeshErrorCode::ReadFailed, path, "file is empty");

  AvatarMesh out;
  out.sourcePath = std::filesystem::absolute(path);
  OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexTexCoord;
  bool ok = false;
  try {
    ok = OpenMesh::IO::read_mesh(out.mesh, path.string(), opt);
  } catch (const std::exception& e) {
    throw MeshError(MeshErrorCode::ReadFailed, path, e.what());
  }
  const bool text = ext == ".obj" || ext == ".off" || ext == ".ply";
  if ((!ok || out.mesh.n_faces() == 0) && text && textHasNonFiniteToken(path))
    throw MeshError(MeshErrorCode::NonFiniteCoordinates, path, "a coordinate is NaN or Inf");
  if (!ok) throw MeshError(MeshErrorCode::ReadFailed, path, "the reader rejected the content");
  if (out.mesh.n_faces() == 0)
    throw MeshError(MeshErrorCode::NoFaces, path, std::to_string(out.mesh.n_vertices()) + " vertices, 0 faces");
  for (auto v : out.mesh.vertices()) {
    const auto& p = out.mesh.point(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw MeshError(MeshErrorCode::NonFiniteCoordinates, path, "vertex " + std::to_string(v.idx()));
  }
  out.hasTexCoords = opt.check(OpenMesh::IO::Options::VertexTexCoord);
  if (ext == ".obj" && out.hasTexCoords) out.texturePath = objDiffuseTexture(path);
  out.mesh.update_normals();
  return out;
}

}  // namespace fc
