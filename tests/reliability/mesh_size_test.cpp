// Size: headers that promise billions of elements must be refused at once, without the
// reader reserving gigabytes first; and a genuinely large mesh must load in bounded time
// and memory (bytes per vertex measured, so a regression to a copy-heavy path shows up).
#include "tests/reliability/reliability_util.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace fc {
namespace {

using test::meshErrorOf;
using test::ScratchDir;

long peakRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;  // kilobytes on Linux
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;  // ASan's shadow memory and redzones make RSS meaningless
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

TEST(MeshSize, HeadersPromisingBillionsFailFastInBoundedMemory) {
  ScratchDir dir;
  std::vector<std::pair<std::string, std::string>> files{
      {"huge.off", "OFF\n3000000000 3000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\n"
                   "property float y\nproperty float z\nelement face 2000000000\n"
                   "property list uchar int vertex_indices\nend_header\n" + std::string(64, '\0')},
      {"huge_ascii.ply", "ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
                         "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n"}};
  // An OM file whose header claims 2^32-1 vertices, faces and edges (counts at bytes 4, 8, 12).
  std::string om = test::readBytes(std::filesystem::path(FC_FUZZ_CORPUS_DIR) / "fuzz_mesh_om" / "octahedron_plain.om");
  ASSERT_GT(om.size(), 16u);
  std::memset(&om[4], 0xff, 12);
  files.emplace_back("huge.om", om);
  // A binary STL promising 2^32-1 triangles.
  std::string stl(80, 's');
  stl += std::string(4, '\xff') + std::string(100, '\0');
  files.emplace_back("huge.stl", stl);

  for (const auto& [name, bytes] : files) {
    const long before = peakRssKb();
    const auto t0 = std::chrono::steady_clock::now();
    const auto code = meshErrorOf(dir.write(name, bytes));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_TRUE(code.has_value()) << name << " loaded";
    EXPECT_LT(s, 5.0) << name;
    if (!kSanitized) EXPECT_LT(peakRssKb() - before, 64 * 1024) << name << ": peak RSS grew by more than 64 MB";
  }
}

// A w×h grid (two triangles per cell) written straight to a binary PLY, without a mesh in memory.
void writeGridPly(const std::filesystem::path& p, int w, int h) {
  std::ofstream out(p, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << w * h
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << 2 * (w - 1) * (h - 1)
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float v[3] = {float(x), float(y), 0.01f * float((x * 7 + y * 3) % 11)};
      out.write(reinterpret_cast<const char*>(v), sizeof v);
    }
  for (int y = 0; y + 1 < h; ++y)
    for (int x = 0; x + 1 < w; ++x) {
      const std::int32_t a = y * w + x, b = a + 1, c = a + w, d = c + 1;
      const unsigned char three = 3;
      const std::int32_t t1[3] = {a, b, d}, t2[3] = {a, d, c};
      out.write(reinterpret_cast<const char*>(&three), 1);
      out.write(reinterpret_cast<const char*>(t1), sizeof t1);
      out.write(reinterpret_cast<const char*>(&three), 1);
      out.write(reinterpret_cast<const char*>(t2), sizeof t2);
    }
}

TEST(MeshSize, MillionVertexMeshLoadsInBoundedTimeAndMemory) {
  ScratchDir dir;
  const int w = kSanitized ? 500 : 1000, h = 1000;  // 1M vertices, 2M faces (half under ASan)
  const auto p = dir.path / "grid.ply";
  writeGridPly(p, w, h);
  const long before = peakRssKb();
  const auto t0 = std::chrono::steady_clock::now();
  const AvatarMesh m = loadAvatarMesh(p);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(m.vertexCount(), w * h);
  EXPECT_EQ(m.faceCount(), 2 * (w - 1) * (h - 1));
  const double bytesPerVertex = double(peakRssKb() - before) * 1024.0 / double(w * h);
  std::printf("[ measure  ] %d vertices: %.2f s, peak RSS +%.0f bytes/vertex\n", w * h, s, bytesPerVertex);
  RecordProperty("seconds", std::to_string(s));
  RecordProperty("bytes_per_vertex", std::to_string(bytesPerVertex));
  if (!kSanitized) {
    EXPECT_LT(s, 60.0);
    // The mesh itself (positions, normals, UVs, six halfedges per vertex, two faces) is
    // ~300 bytes per vertex; the bound allows the reader's transient buffers, not a copy more.
    EXPECT_LT(bytesPerVertex, 1000.0);
  }
}

}  // namespace
}  // namespace fc
