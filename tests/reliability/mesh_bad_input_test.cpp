// Bad bytes in every mesh format: empty, truncated, random garbage (also behind a valid
// magic), NaN/Inf coordinates and files without faces. Each must end in the MeshError code
// that names the problem, never in a crash, a hang or a half-loaded mesh.
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/save_avatar_mesh.h"
#include "tests/reliability/reliability_util.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace fc {
namespace {

using test::meshErrorOf;
using test::ScratchDir;

const std::vector<std::string> kFormats{".obj", ".ply", ".off", ".stl", ".om"};

// The default avatar in format `ext`, as OpenMesh writes it (binary where OpenMesh prefers it).
std::string avatarBytes(const ScratchDir& dir, const std::string& ext, bool binary) {
  const auto p = dir.path / ("avatar" + ext);
  AvatarMesh m = loadAvatarMesh(builtinAvatarPath());
  OpenMesh::IO::Options opt;
  if (binary) opt += OpenMesh::IO::Options::Binary;
  EXPECT_TRUE(OpenMesh::IO::write_mesh(m.mesh, p.string(), opt));
  return test::readBytes(p);
}

std::string randomBytes(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::string s(n, '\0');
  for (char& c : s) c = char(rng() & 0xff);
  return s;
}

class EveryFormat : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryFormat, EmptyFileIsReadFailed) {
  ScratchDir dir;
  EXPECT_EQ(meshErrorOf(dir.write("empty" + GetParam(), "")), MeshErrorCode::ReadFailed);
}

TEST_P(EveryFormat, RandomGarbageIsRefused) {
  ScratchDir dir;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto code = meshErrorOf(dir.write("garbage" + GetParam(), randomBytes(64u << (seed % 8), seed)));
    ASSERT_TRUE(code.has_value()) << "seed " << seed;
    EXPECT_TRUE(*code == MeshErrorCode::ReadFailed || *code == MeshErrorCode::NoFaces) << toString(*code);
  }
}

TEST_P(EveryFormat, GarbageAfterAValidHeaderIsRefused) {
  ScratchDir dir;
  const std::string valid = avatarBytes(dir, GetParam(), GetParam() != ".obj");
  // Keep the first 100 bytes (magic, counts) and replace the body with noise of the same size.
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const std::string bytes = valid.substr(0, 100) + randomBytes(valid.size() - 100, seed);
    const auto code = meshErrorOf(dir.write("noisy" + GetParam(), bytes));
    // OBJ has no header and STL's binary count is still right, so noise can parse as
    // a (nonsense but finite) mesh; what must never happen is any other outcome.
    if (GetParam() != ".obj" && GetParam() != ".stl") EXPECT_TRUE(code.has_value()) << "seed " << seed;
  }
}

TEST_P(EveryFormat, TruncatedFileIsRefused) {
  ScratchDir dir;
  for (bool binary : {false, true}) {
    if (GetParam() == ".om" && !binary) continue;  // OM is binary only
    const std::string valid = avatarBytes(dir, GetParam(), binary);
    for (double keep : {0.02, 0.3, 0.6, 0.95}) {
      const auto n = std::size_t(double(valid.size()) * keep);
      const auto code = meshErrorOf(dir.write("cut" + GetParam(), valid.substr(0, n)));
      const std::string what = std::string(binary ? "binary" : "text") + " cut to " + std::to_string(n);
      if (GetParam() == ".obj" || (GetParam() == ".stl" && !binary)) {
        // No declared counts: a cut text file is a smaller mesh (or none), never a crash.
        if (code) EXPECT_TRUE(*code == MeshErrorCode::ReadFailed || *code == MeshErrorCode::NoFaces) << what;
      } else {
        ASSERT_TRUE(code.has_value()) << what << " loaded as if complete";
        EXPECT_TRUE(*code == MeshErrorCode::ReadFailed || *code == MeshErrorCode::NoFaces) << what << ": " << toString(*code);
      }
    }
  }
}

TEST_P(EveryFormat, NonFiniteCoordinateIsNamed) {
  ScratchDir dir;
  AvatarMesh m = loadAvatarMesh(builtinAvatarPath());
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    m.mesh.set_point(m.mesh.vertex_handle(11), TriMesh::Point(0, bad, 0));
    for (bool binary : {false, true}) {
      const auto p = dir.path / ("nonfinite" + GetParam());
      OpenMesh::IO::Options opt;
      if (binary) opt += OpenMesh::IO::Options::Binary;
      ASSERT_TRUE(OpenMesh::IO::write_mesh(m.mesh, p.string(), opt));
      EXPECT_EQ(meshErrorOf(p), MeshErrorCode::NonFiniteCoordinates) << (binary ? "binary " : "text ") << bad;
    }
  }
}

TEST_P(EveryFormat, PointsWithoutFacesAreNoFaces) {
  ScratchDir dir;
  TriMesh points;
  for (int i = 0; i < 5; ++i) points.add_vertex(TriMesh::Point(float(i), float(i * i), 1.f));
  const auto p = dir.path / ("points" + GetParam());
  ASSERT_TRUE(OpenMesh::IO::write_mesh(points, p.string()));
  const auto code = meshErrorOf(p);
  // STL stores only triangles, so a point cloud is an STL without anything in it.
  if (GetParam() == ".stl")
    EXPECT_TRUE(code == MeshErrorCode::NoFaces || code == MeshErrorCode::ReadFailed);
  else
    EXPECT_EQ(code, MeshErrorCode::NoFaces);
}

INSTANTIATE_TEST_SUITE_P(Formats, EveryFormat, ::testing::ValuesIn(kFormats),
                         [](const auto& info) { return info.param.substr(1); });

TEST(MeshBadInput, HandWrittenTextCases) {
  ScratchDir dir;
  struct Case {
    const char* name;
    const char* text;
    MeshErrorCode code;
  };
  const Case cases[] = {
      {"header_only.off", "OFF\n", MeshErrorCode::ReadFailed},
      {"counts_on_keyword_line.off", "OFF 0 0 5 2 ", MeshErrorCode::ReadFailed},
      {"short_count_line.off", "OFF\n0 1\n0 -3\n\n3 1 2 4\n", MeshErrorCode::ReadFailed},
      {"garbage_in_vertex_line.off", "OFF\n3 1 0\n0 0 0 \xff\xff 55\n1 0 0\n0 1 0\n3 0 1 2\n", MeshErrorCode::ReadFailed},
      {"short_vertex_line.off", "OFF\n3 1 0\n0 0\n1 0 0\n0 1 0\n3 0 1 2\n", MeshErrorCode::ReadFailed},
      {"letters_in_face_line.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 x\n", MeshErrorCode::ReadFailed},
      {"binary_after_two_spaces.off", "OFF  BINARY\n\x03\0\0\0\x01\0\0\0\0\0\0\0", MeshErrorCode::ReadFailed},
      {"numbers_after_face_corners.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 4294967299\n3 0 1 2\n", MeshErrorCode::ReadFailed},
      {"colour_on_plain_off_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0 0\n", MeshErrorCode::ReadFailed},
      {"comment_before_counts.off", "OFF\n# 3 1\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", MeshErrorCode::ReadFailed},
      {"indented_comment_before_counts.off", "OFF\n  # c\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", MeshErrorCode::ReadFailed},
      {"counts_lie.off", "OFF\n4000000000 1 0\n0 0 0\n", MeshErrorCode::ReadFailed},
      {"no_faces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", MeshErrorCode::NoFaces},
      {"face_corners_lie.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n", MeshErrorCode::ReadFailed},
      {"nan.off", "OFF\n3 1 0\n0 0 0\nnan 1 0\n0 1 0\n3 0 1 2\n", MeshErrorCode::NonFiniteCoordinates},
      {"inf.obj", "v 0 0 0\nv 1 0 0\nv 0 -inf 0\nf 1 2 3\n", MeshErrorCode::NonFiniteCoordinates},
      {"only_comments.obj", "# nothing\n# here\n", MeshErrorCode::NoFaces},
      {"face_before_vertices_missing.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n", MeshErrorCode::ReadFailed},
      {"texcoord_on_missing_vertex.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 9/1\n", MeshErrorCode::ReadFailed},
      {"not_ply.ply", "plyx\nformat ascii 1.0\nend_header\n", MeshErrorCode::ReadFailed},
      {"property_first.ply", "ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nend_header\n0\n", MeshErrorCode::ReadFailed},
      {"no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n", MeshErrorCode::ReadFailed},
      {"huge_count.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
                         "property float y\nproperty float z\nend_header\n", MeshErrorCode::ReadFailed},
      {"empty_solid.stl", "solid nothing\nendsolid nothing\n", MeshErrorCode::NoFaces},
  };
  for (const auto& c : cases) {
    const auto code = meshErrorOf(dir.write(c.name, c.text));
    ASSERT_TRUE(code.has_value()) << c.name << " loaded";
    EXPECT_EQ(*code, c.code) << c.name << ": got " << toString(*code);
  }
}

TEST(MeshBadInput, BinaryOffWithColoursIsRefusedWithAReason) {
  // Its record sizes cannot be checked before OpenMesh reads them (check_mesh_file.cpp).
  ScratchDir dir;
  std::string off = "COFF BINARY\n";
  const std::int32_t counts[] = {3, 1, 0};
  off.append(reinterpret_cast<const char*>(counts), sizeof counts);
  off += std::string(3 * 16, '\0');
  const auto p = dir.write("colours_binary.off", off);
  try {
    loadAvatarMesh(p);
    FAIL() << "loaded";
  } catch (const MeshError& e) {
    EXPECT_EQ(e.code(), MeshErrorCode::ReadFailed);
    EXPECT_NE(std::string(e.what()).find("save it as text OFF, PLY or OBJ"), std::string::npos) << e.what();
  }
}

TEST(MeshBadInput, PlyHeaderLinesHoldExactlyTheWordsOfTheirKeyword) {
  // OpenMesh reads a PLY header as a stream of words: a word too many on a line becomes the
  // next keyword there, and a property whose name swallows "end_header" made it loop at the
  // end of the file for ever (issue 21's finding: a vertical tab between two properties).
  ScratchDir dir;
  const std::string body = "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n";
  const std::string faces = "element face 1\nproperty list uchar int vertex_indices\n";
  struct Case {
    const char* name;
    std::string text;
    const char* reason;
  };
  const Case cases[] = {
      {"vertical_tab.ply", head + "property float z\vproperty floces\n" + faces + body, "'property' takes a type and a name"},
      {"extra_word.ply", head + "property float z w\n" + faces + body, "'property' takes a type and a name"},
      {"list_extra_word.ply", head + "property float z\nelement face 1\nproperty list uchar int vertex_indices x\n" + body,
       "'property' takes 'list', two types and a name"},
      {"element_extra.ply", head + "property float z\nelement face 1 2\nproperty list uchar int vertex_indices\n" + body,
       "'element' takes a name and a count"},
      {"format_extra.ply", "ply\nformat ascii 1.0 element\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\n" + faces + body, "'format' takes a format and a version"},
      {"obj_info_keyword.ply", head + "property float z\nobj_info end_header\n" + faces + body, "obj_info holds the keyword"},
  };
  for (const auto& c : cases) {
    try {
      loadAvatarMesh(dir.write(c.name, c.text));
      ADD_FAILURE() << c.name << " loaded";
    } catch (const MeshError& e) {
      EXPECT_EQ(e.code(), MeshErrorCode::ReadFailed) << c.name;
      EXPECT_NE(std::string(e.what()).find(c.reason), std::string::npos) << c.name << ": " << e.what();
    }
  }
  // The same file written plainly (with a comment and a harmless obj_info) still loads.
  const auto ok = dir.write("plain.ply", head + "comment made by hand, with words\nobj_info num_cols 3\nproperty float z\n" +
                                             faces + body);
  EXPECT_EQ(loadAvatarMesh(ok).faceCount(), 1);
}

TEST(MeshBadInput, BinaryStlCountLargerThanFile) {
  ScratchDir dir;
  std::string stl(80, ' ');
  const std::uint32_t n = 0xffffffffu;  // four billion triangles promised, none present
  stl.append(reinterpret_cast<const char*>(&n), 4);
  stl += randomBytes(50, 3);
  const auto code = meshErrorOf(dir.write("lying.stl", stl));
  ASSERT_TRUE(code.has_value());
  EXPECT_TRUE(*code == MeshErrorCode::ReadFailed || *code == MeshErrorCode::NoFaces) << toString(*code);
}

TEST(MeshBadInput, ErrorsNameTheProblem) {
  ScratchDir dir;
  try {
    loadAvatarMesh(dir.write("property_first.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n"));
    FAIL() << "loaded";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("property before any element"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fc
