// Loading every supported format, and every typed error, through OpenMesh's readers.
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/mesh/save_avatar_mesh.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>

namespace fc {
namespace {

namespace fs = std::filesystem;

fs::path tempDir() {
  const auto d = fs::temp_directory_path() / ("fc_mesh_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

fs::path writeText(const std::string& name, const std::string& text) {
  const auto p = tempDir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

MeshErrorCode codeOf(const fs::path& p) {
  try {
    loadAvatarMesh(p);
  } catch (const MeshError& e) {
    return e.code();
  }
  ADD_FAILURE() << "expected a MeshError for " << p;
  return MeshErrorCode::WriteFailed;
}

TEST(LoadAvatarMesh, DefaultAvatarIsTexturedFace) {
  const AvatarMesh m = loadAvatarMesh(builtinAvatarPath());
  EXPECT_EQ(m.vertexCount(), 468);
  EXPECT_EQ(m.faceCount(), 880);
  ASSERT_TRUE(m.hasTexCoords);
  EXPECT_EQ(m.texturePath.filename(), "astronaut.png");
  EXPECT_TRUE(fs::exists(m.texturePath));
  // UVs are the photo positions: all in [0,1] and not all equal.
  float umin = 1, umax = 0;
  for (auto v : m.mesh.vertices()) {
    const auto t = m.mesh.texcoord2D(v);
    EXPECT_GE(t[0], 0.f);
    EXPECT_LE(t[0], 1.f);
    umin = std::min(umin, t[0]);
    umax = std::max(umax, t[0]);
  }
  EXPECT_GT(umax - umin, 0.1f);
  // The outer eye corners (33, 263) are 90 units apart, as SOURCE.md says.
  const auto p = m.positions();
  EXPECT_NEAR((p.row(33) - p.row(263)).norm(), 90.0, 0.05);
}

TEST(LoadAvatarMesh, NormalsPointOutOfTheFace) {
  const AvatarMesh m = loadAvatarMesh(builtinAvatarPath());
  int forward = 0;
  for (auto f : m.mesh.faces()) forward += m.mesh.normal(f)[2] > 0;
  EXPECT_GT(forward, 800);  // SOURCE.md: 843 of 880 face +Z
}

TEST(LoadAvatarMesh, SuzanneWithoutMtlLoadsUntextured) {
  const AvatarMesh m = loadAvatarMesh(builtinAvatarPath("suzanne"));
  EXPECT_EQ(m.vertexCount(), 2012);
  EXPECT_EQ(m.faceCount(), 3936);
  EXPECT_TRUE(m.texturePath.empty());
}

class EveryFormat : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryFormat, RoundTripKeepsTopologyAndPositions) {
  const AvatarMesh src = loadAvatarMesh(builtinAvatarPath());
  const auto out = tempDir() / ("face" + GetParam());
  saveAvatarMesh(src, out);
  const AvatarMesh back = loadAvatarMesh(out);
  // STL stores a triangle soup: OpenMesh merges coincident vertices on read.
  EXPECT_EQ(back.faceCount(), src.faceCount());
  EXPECT_EQ(back.vertexCount(), src.vertexCount());
  const auto a = src.bounds(), b = back.bounds();
  EXPECT_NEAR((a.min() - b.min()).norm(), 0.0, 1e-3);
  EXPECT_NEAR((a.max() - b.max()).norm(), 0.0, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Formats, EveryFormat, ::testing::Values(".obj", ".ply", ".off", ".stl", ".om"),
                         [](const auto& info) { return info.param.substr(1); });

TEST(LoadAvatarMesh, MissingFile) { EXPECT_EQ(codeOf("/nonexistent/face.obj"), MeshErrorCode::FileNotFound); }

TEST(LoadAvatarMesh, DirectoryIsNotAFile) { EXPECT_EQ(codeOf(tempDir()), MeshErrorCode::FileNotFound); }

TEST(LoadAvatarMesh, UnknownFormat) {
  EXPECT_EQ(codeOf(writeText("face.xyz", "1 2 3\n")), MeshErrorCode::UnknownFormat);
}

TEST(LoadAvatarMesh, EmptyFile) { EXPECT_EQ(codeOf(writeText("empty.obj", "")), MeshErrorCode::ReadFailed); }

TEST(LoadAvatarMesh, NoFaces) {
  EXPECT_EQ(codeOf(writeText("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")), MeshErrorCode::NoFaces);
}

TEST(LoadAvatarMesh, NonFiniteCoordinates) {
  EXPECT_EQ(codeOf(writeText("nan.off", "OFF\n3 1 0\n0 0 0\nnan 1 0\n0 1 0\n3 0 1 2\n")),
            MeshErrorCode::NonFiniteCoordinates);
  EXPECT_EQ(codeOf(writeText("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n")),
            MeshErrorCode::NonFiniteCoordinates);
}

TEST(LoadAvatarMesh, NonFiniteInBinaryFormats) {
  // Binary files carry raw floats, so a NaN reaches the mesh: written here by OpenMesh itself.
  AvatarMesh m = loadAvatarMesh(builtinAvatarPath());
  m.mesh.set_point(m.mesh.vertex_handle(7), TriMesh::Point(0, std::numeric_limits<float>::quiet_NaN(), 0));
  for (const std::string ext : {".om", ".ply"}) {
    const auto p = tempDir() / ("nan" + ext);
    OpenMesh::IO::Options opt = OpenMesh::IO::Options::Binary;
    ASSERT_TRUE(OpenMesh::IO::write_mesh(m.mesh, p.string(), opt));
    EXPECT_EQ(codeOf(p), MeshErrorCode::NonFiniteCoordinates) << ext;
  }
}

TEST(LoadAvatarMesh, TruncatedBinaryFails) {
  // A binary STL header promising 1000 triangles but holding none.
  std::string stl(80, ' ');
  const uint32_t n = 1000;
  stl.append(reinterpret_cast<const char*>(&n), 4);
  const auto code = codeOf(writeText("trunc.stl", stl));
  EXPECT_TRUE(code == MeshErrorCode::ReadFailed || code == MeshErrorCode::NoFaces) << toString(code);
}

TEST(LoadAvatarMesh, ErrorMessageNamesFileAndProblem) {
  try {
    loadAvatarMesh("/nonexistent/face.obj");
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/face.obj"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos);
  }
}

}  // namespace
}  // namespace fc
