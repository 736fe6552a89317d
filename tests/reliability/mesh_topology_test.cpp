// Faces that are wrong in shape rather than in bytes: repeated corners, zero area, an edge
// shared by three faces, a bow-tie vertex, corners that do not exist. The loader's rule:
// a face naming a missing vertex makes the file unreadable (ReadFailed); a face repeating a
// corner is dropped (and a mesh of nothing else has NoFaces); zero-area and non-manifold
// faces are kept (OpenMesh gives a non-manifold face its own copies of the shared vertices),
// with a sound halfedge structure and finite normals, so nothing downstream loops or NaNs.
#include "core/mesh/check_connectivity.h"
#include "tests/reliability/reliability_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fc {
namespace {

using test::meshErrorOf;
using test::ScratchDir;

void expectSound(const AvatarMesh& m) {
  EXPECT_EQ(connectivityProblem(m.mesh), "");
  for (auto f : m.mesh.faces()) {
    const auto n = m.mesh.normal(f);
    EXPECT_TRUE(std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2])) << "face " << f.idx();
  }
  for (auto v : m.mesh.vertices()) {
    const auto n = m.mesh.normal(v);
    EXPECT_TRUE(std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2])) << "vertex " << v.idx();
  }
}

TEST(MeshTopology, FacesThatRepeatACornerAreDropped) {
  ScratchDir dir;
  EXPECT_EQ(meshErrorOf(dir.write("all_degenerate.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 1 2\nf 2 3 3\n")),
            MeshErrorCode::NoFaces);
  EXPECT_EQ(meshErrorOf(dir.write("all_degenerate.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0 1\n3 1 2 2\n")),
            MeshErrorCode::NoFaces);
  const AvatarMesh m = loadAvatarMesh(dir.write("one_good.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 1 2\nf 1 2 3\n"));
  EXPECT_EQ(m.faceCount(), 1);
  expectSound(m);
}

TEST(MeshTopology, ZeroAreaFacesLoadWithFiniteNormals) {
  ScratchDir dir;
  // Three collinear corners and three coincident ones: valid indices, no area.
  const AvatarMesh m = loadAvatarMesh(dir.write(
      "flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 5 5 5\nv 5 5 5\nv 5 5 5\nf 1 2 3\nf 4 5 6\n"));
  EXPECT_EQ(m.faceCount(), 2);
  expectSound(m);
}

TEST(MeshTopology, EdgeSharedByThreeFacesKeepsEveryFace) {
  ScratchDir dir;
  // Edge 1-2 has three faces: the third cannot join the halfedge structure as it is.
  const AvatarMesh m = loadAvatarMesh(dir.write(
      "fin.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n"));
  EXPECT_EQ(m.faceCount(), 3);
  EXPECT_GT(m.vertexCount(), 5);  // the non-manifold face got its own vertices
  expectSound(m);
}

TEST(MeshTopology, BowTieVertexKeepsEveryFace) {
  ScratchDir dir;
  // Two triangles touching at vertex 1 only, then a third that closes one fan inconsistently.
  const AvatarMesh m = loadAvatarMesh(dir.write(
      "bowtie.off", "OFF\n5 3 0\n0 0 0\n1 1 0\n1 -1 0\n-1 1 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n3 0 2 1\n"));
  EXPECT_EQ(m.faceCount(), 3);
  expectSound(m);
}

TEST(MeshTopology, CornerOutsideTheVertexListIsReadFailed) {
  ScratchDir dir;
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"big.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"},
           {"negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n"},
           {"zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"},
           {"big.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"},
           {"big.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"}}) {
    EXPECT_EQ(meshErrorOf(dir.write(name, text)), MeshErrorCode::ReadFailed) << name;
  }
}

TEST(MeshTopology, ConnectivityCheckCatchesABrokenLoop) {
  // What a garbage OM file can produce: a face whose halfedges do not close.
  TriMesh m;
  const auto a = m.add_vertex({0, 0, 0}), b = m.add_vertex({1, 0, 0}), c = m.add_vertex({0, 1, 0}),
             d = m.add_vertex({1, 1, 0});
  m.add_face(a, b, c);
  m.add_face(b, d, c);
  ASSERT_EQ(connectivityProblem(m), "");
  const auto h = m.halfedge_handle(m.face_handle(0));
  m.set_next_halfedge_handle(h, m.halfedge_handle(m.face_handle(1)));
  EXPECT_NE(connectivityProblem(m), "");
}

}  // namespace
}  // namespace fc
