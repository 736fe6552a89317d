#include "core/rig/mesh_hash.h"

#include <cstdint>
#include <cstring>
#include <cstdio>

namespace fc {
namespace {

struct Fnv1a64 {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) {
      h ^= b[i];
      h *= 1099511628211ull;
    }
  }
  void u32(std::uint32_t v) {
    // Fixed little-endian byte order so the hash is the same on every machine.
    unsigned char b[4] = {static_cast<unsigned char>(v), static_cast<unsigned char>(v >> 8),
                          static_cast<unsigned char>(v >> 16), static_cast<unsigned char>(v >> 24)};
    bytes(b, 4);
  }
};

}  // namespace

std::string meshHash(const AvatarMesh& m) {
  Fnv1a64 f;
  f.u32(std::uint32_t(m.mesh.n_vertices()));
  f.u32(std::uint32_t(m.mesh.n_faces()));
  for (auto v : m.mesh.vertices()) {
    const auto& p = m.mesh.point(v);
    for (int c = 0; c < 3; ++c) {
      float x = p[c];
      if (x == 0.0f) x = 0.0f;  // -0 and +0 are the same shape
      std::uint32_t bits;
      std::memcpy(&bits, &x, 4);
      f.u32(bits);
    }
  }
  for (auto fh : m.mesh.faces())
    for (auto v : m.mesh.fv_range(fh)) f.u32(std::uint32_t(v.idx()));
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(f.h));
  return buf;
}

}  // namespace fc
