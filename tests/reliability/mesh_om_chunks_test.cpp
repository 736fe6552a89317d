// OpenMesh's .om reader asserts (abort: Debian builds it with assertions) on chunk headers it
// does not expect, e.g. a vertex position chunk that is not 3D (fuzz_mesh_om, finding #7).
// core/mesh/check_om_file.cpp walks the chunk stream first. These tests damage a valid .om
// file in every single bit and at every length: each result must load or be refused with a
// MeshError, never abort or hang (an abort ends this test binary, which fails the test).
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/save_avatar_mesh.h"
#include "tests/reliability/reliability_util.h"

#include <gtest/gtest.h>

namespace fc {
namespace {

namespace fs = std::filesystem;

const fs::path kOmCorpus = fs::path(FC_FUZZ_CORPUS_DIR) / "fuzz_mesh_om";

std::string messageOf(const fs::path& p) {
  try {
    loadAvatarMesh(p);
  } catch (const MeshError& e) {
    return e.what();
  }
  return {};
}

TEST(OmChunks, TheFuzzersDimensionAssertInputIsRefusedNamingTheChunk) {
  const fs::path p = kOmCorpus / "regression-vertex-chunk-dimension-assert.om";
  ASSERT_TRUE(fs::exists(p));
  const std::string m = messageOf(p);
  EXPECT_NE(m.find("dimension 1"), std::string::npos) << m;
  EXPECT_NE(m.find("vertex position"), std::string::npos) << m;
}

// Finding #27 (issue 21's campaign, fuzz_mesh_om seed 42): a version-1.x file (faces added by
// their corners) with a vertex topology chunk, which set vertices' halfedges to halfedges that
// never exist; add_face then asserted in OpenMesh's ArrayKernel::halfedge (abort).
TEST(OmChunks, TopologyChunkInAVersion1FileIsRefused) {
  const fs::path p = kOmCorpus / "regression-topology-chunk-in-1x-file.om";
  ASSERT_TRUE(fs::exists(p));
  const std::string m = messageOf(p);
  EXPECT_NE(m.find("topology came with format 2.0"), std::string::npos) << m;
  EXPECT_NE(m.find("this file is version 1."), std::string::npos) << m;
}

// Finding #28 (fuzz_mesh_om seed 53): a halfedge texcoord chunk whose header gives another
// scalar size than the two floats the reader takes per halfedge; the pre-check skipped it by
// the header's size, so it and the reader parted ways and the reader asserted on a vertex
// position chunk the pre-check never saw. Now walked as the reader reads it, and that chunk
// (1-D positions) is refused.
TEST(OmChunks, HalfedgeTexcoordChunkIsWalkedAsTheReaderReadsIt) {
  const fs::path p = kOmCorpus / "regression-halfedge-texcoord-chunk-size.om";
  ASSERT_TRUE(fs::exists(p));
  const std::string m = messageOf(p);
  EXPECT_NE(m.find("chunk 1 (vertex position) has dimension 1"), std::string::npos) << m;
}

TEST(OmChunks, EverySingleBitFlipLoadsOrIsRefused) {
  test::ScratchDir dir;
  const std::string good = test::readBytes(kOmCorpus / "octahedron.om");
  ASSERT_GT(good.size(), 100u);
  ASSERT_FALSE(test::meshErrorOf(dir.write("good.om", good)));
  int loaded = 0, refused = 0, dimensionRefusals = 0;
  for (size_t i = 0; i < good.size(); ++i)
    for (int bit = 0; bit < 8; ++bit) {
      std::string bad = good;
      bad[i] = char(bad[i] ^ (1 << bit));
      const fs::path p = dir.write("flip.om", bad);
      const std::string m = messageOf(p);  // a MeshError or nothing; anything else fails the test
      if (m.empty()) {
        ++loaded;
      } else {
        ++refused;
        dimensionRefusals += m.find("dimension") != std::string::npos;
      }
    }
  EXPECT_EQ(loaded + refused, int(good.size()) * 8);
  // The chunk headers' dimension bits are among the flipped ones: those are caught by name.
  EXPECT_GE(dimensionRefusals, 5);
  RecordProperty("loaded", loaded);
  RecordProperty("refused", refused);
}

TEST(OmChunks, EveryTruncationLoadsOrIsRefused) {
  test::ScratchDir dir;
  const std::string good = test::readBytes(kOmCorpus / "octahedron.om");
  int refused = 0;
  for (size_t n = 0; n < good.size(); ++n) refused += test::meshErrorOf(dir.write("cut.om", good.substr(0, n))).has_value();
  // Cutting anywhere before the face topology leaves no faces: at least those are refused.
  EXPECT_GE(refused, int(good.size()) - 12);
}

TEST(OmChunks, CustomPropertyChunkIsRefused) {
  test::ScratchDir dir;
  std::string om = test::readBytes(kOmCorpus / "octahedron.om");
  ASSERT_GE(om.size(), 2u);
  om.resize(om.size() - 2);  // drop the end-of-chunks sentinel
  // A named vertex custom chunk ("x", type "float"), its block size, then the sentinel again.
  const unsigned header = 0x0002 /*named*/ | (6u << 5) /*custom*/;
  om += char(header & 0xff);
  om += char(header >> 8);
  om += std::string("\x01x", 2);
  om += std::string("\x05" "float", 6);
  om += std::string("\x18\0\0\0", 4);
  om += std::string(24, '\0');
  om += std::string("\x1c\0", 2);
  const std::string m = messageOf(dir.write("custom.om", om));
  EXPECT_NE(m.find("custom"), std::string::npos) << m;
}

TEST(OmChunks, MeshWrittenByOpenMeshStillLoads) {
  // The walk must agree with what OpenMesh's own writer produces, not only the seeds.
  test::ScratchDir dir;
  const AvatarMesh avatar = loadAvatarMesh(builtinAvatarPath());
  const fs::path p = dir.path / "avatar.om";
  saveAvatarMesh(avatar, p);
  const AvatarMesh back = loadAvatarMesh(p);
  EXPECT_EQ(back.vertexCount(), avatar.vertexCount());
}

}  // namespace
}  // namespace fc
