#include "core/mesh/load_avatar_mesh.h"

#include "core/mesh/check_connectivity.h"
#include "core/mesh/check_mesh_file.h"
#include "core/mesh/guarded_importer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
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
// OBJ is always text; OFF unless its keyword line says BINARY; PLY when its header says ascii.
bool isTextMeshFile(const std::filesystem::path& p, const std::string& ext) {
  if (ext == ".obj") return true;
  if (ext != ".off" && ext != ".ply") return false;
  std::ifstream in(p, std::ios::binary);
  std::string head(512, '\0');
  in.read(&head[0], std::streamsize(head.size()));
  head.resize(size_t(in.gcount()));
  if (ext == ".off") return head.substr(0, head.find('\n')).find("BINARY") == std::string::npos;
  return head.find("format ascii") != std::string::npos;
}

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

// OpenMesh's STL reader merges corners through an ordered map, where a NaN compares equal to
// everything: NaN corners silently vanish into other vertices. Look for them in the file.
bool stlHasNonFinite(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  char header[80];
  std::uint32_t n = 0;
  if (!in.read(header, 80) || !in.read(reinterpret_cast<char*>(&n), 4)) return false;
  std::error_code ec;
  if (std::filesystem::file_size(p, ec) != 84 + 50 * std::uintmax_t(n)) return textHasNonFiniteToken(p);  // ASCII STL
  float tri[12];
  for (std::uint32_t i = 0; i < n && in.read(reinterpret_cast<char*>(tri), sizeof tri) && in.ignore(2); ++i)
    for (int k = 3; k < 12; ++k)  // skip the facet normal: only corners become vertices
      if (!std::isfinite(tri[k])) return true;
  return false;
}

}  // namespace

const std::vector<std::string>& supportedMeshExtensions() {
  static const std::vector<std::string> exts{".obj", ".ply", ".off", ".stl", ".om"};
  return exts;
}

std::string supportedMeshExtension(const std::filesystem::path& path) {
  const std::string ext = lowerExtension(path);
  const auto& exts = supportedMeshExtensions();
  return std::find(exts.begin(), exts.end(), ext) == exts.end() ? std::string() : ext;
}

AvatarMesh loadAvatarMesh(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw MeshError(MeshErrorCode::FileNotFound, path, "");
  const std::string ext = supportedMeshExtension(path);
  if (ext.empty()) throw MeshError(MeshErrorCode::UnknownFormat, path, "supported: .obj .ply .off .stl .om");
  if (std::filesystem::file_size(path, ec) == 0)
    throw MeshError(MeshErrorCode::ReadFailed, path, "file is empty");

  if (const std::string why = meshFileProblem(path, ext); !why.empty())
    throw MeshError(MeshErrorCode::ReadFailed, path, why);
  // Before OpenMesh: its ASCII PLY reader, on a "nan" token, goes on with an uninitialised
  // face count and can allocate without bound (seen: a test hanging at 12 GB, one run in two).
  if (isTextMeshFile(path, ext) && textHasNonFiniteToken(path))
    throw MeshError(MeshErrorCode::NonFiniteCoordinates, path, "a coordinate is NaN or Inf");

  AvatarMesh out;
  out.sourcePath = std::filesystem::absolute(path);
  OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexTexCoord;
  bool ok = false;
  std::size_t badRefs = 0;
  try {
    // read_mesh() with a GuardedImporter in place of OpenMesh's unchecked one (see its header).
    out.mesh.clear();
    GuardedImporter importer(out.mesh, std::filesystem::file_size(path, ec));
    ok = OpenMesh::IO::IOManager().read(path.string(), importer, opt);
    badRefs = importer.badReferences();
  } catch (const std::bad_alloc&) {
    throw MeshError(MeshErrorCode::ReadFailed, path, "out of memory: the file declares more than can be loaded");
  } catch (const std::exception& e) {
    throw MeshError(MeshErrorCode::ReadFailed, path, e.what());
  }
  const bool text = ext == ".obj" || ext == ".off" || ext == ".ply";
  if ((!ok || out.mesh.n_faces() == 0 || badRefs > 0) && text && textHasNonFiniteToken(path))
    throw MeshError(MeshErrorCode::NonFiniteCoordinates, path, "a coordinate is NaN or Inf");
  if (ext == ".stl" && stlHasNonFinite(path))
    throw MeshError(MeshErrorCode::NonFiniteCoordinates, path, "a corner coordinate is NaN or Inf");
  if (!ok) throw MeshError(MeshErrorCode::ReadFailed, path, "the reader rejected the content");
  if (badRefs > 0)
    throw MeshError(MeshErrorCode::ReadFailed, path,
                    std::to_string(badRefs) + " reference(s) to vertices or faces the file does not have");
  if (out.mesh.n_faces() == 0)
    throw MeshError(MeshErrorCode::NoFaces, path, std::to_string(out.mesh.n_vertices()) + " vertices, 0 faces");
  if (const std::string why = connectivityProblem(out.mesh); !why.empty())
    throw MeshError(MeshErrorCode::ReadFailed, path, "inconsistent connectivity: " + why);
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
