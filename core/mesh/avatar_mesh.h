#pragma once
// The avatar mesh: an OpenMesh triangle mesh plus what the studio needs to draw it
// (per-vertex texture coordinates and the texture image). Everything downstream
// (rig, deformation, views) works on this one type.

#include <OpenMesh/Core/IO/MeshIO.hh>  // must precede the kernel include (OpenMesh rule)
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <filesystem>
#include <string>

namespace fc {

struct AvatarMeshTraits : public OpenMesh::DefaultTraits {
  VertexAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::TexCoord2D);
  FaceAttributes(OpenMesh::Attributes::Normal);
  HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<AvatarMeshTraits>;

// Vertex positions as an N×3 row-major matrix (row i = vertex i), the shape
// every numeric routine in core/ takes.
using Positions = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct AvatarMesh {
  TriMesh mesh;
  std::filesystem::path sourcePath;   // file it was loaded from (empty if built in memory)
  std::filesystem::path texturePath;  // absolute path of the diffuse texture, empty if none
  bool hasTexCoords = false;          // true when the file carried per-vertex UVs

  int vertexCount() const { return static_cast<int>(mesh.n_vertices()); }
  int faceCount() const { return static_cast<int>(mesh.n_faces()); }

  // N×3 copy of the vertex positions.
  Positions positions() const;
  // Replace the positions (rows must equal vertexCount()) and recompute normals.
  void setPositions(const Positions& p);
  Eigen::AlignedBox3d bounds() const;
};

}  // namespace fc
