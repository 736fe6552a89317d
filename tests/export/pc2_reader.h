#pragma once
// A reader of PC2 point caches (the layout core/export/point_cache.h writes: "POINTCACHE2\0",
// int32 version, int32 vertex count, float start frame, float sampling, int32 frame count,
// then float32 x y z per vertex per frame, little-endian), independent of the writer: the
// export test reads its file with it, and tests/fuzz/fuzz_pc2.cpp feeds it damaged files.
// Contract: std::runtime_error naming what is wrong, or a cache whose header agrees with its
// size and whose every position is finite.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace fc::testing {

struct Pc2 {
  int version = 0;
  std::int32_t vertices = 0, frames = 0;
  float start = 0, sampling = 0;
  std::vector<float> xyz;  // frames × vertices × 3
  const float* frame(int i) const { return xyz.data() + std::size_t(i) * std::size_t(vertices) * 3; }
};

inline Pc2 readPc2(const std::string& b) {
  constexpr std::size_t kHeader = 32;
  if (b.size() < kHeader) throw std::runtime_error("PC2: " + std::to_string(b.size()) + " bytes, shorter than the 32-byte header");
  if (std::memcmp(b.data(), "POINTCACHE2\0", 12) != 0) throw std::runtime_error("PC2: no POINTCACHE2 signature");
  auto i32 = [&](std::size_t at) {
    std::uint32_t u = 0;
    for (int k = 3; k >= 0; --k) u = u << 8 | static_cast<unsigned char>(b[at + std::size_t(k)]);
    return static_cast<std::int32_t>(u);
  };
  auto f32 = [&](std::size_t at) {
    const std::uint32_t u = static_cast<std::uint32_t>(i32(at));
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
  };
  Pc2 c;
  c.version = i32(12);
  c.vertices = i32(16);
  c.start = f32(20);
  c.sampling = f32(24);
  c.frames = i32(28);
  if (c.version != 1) throw std::runtime_error("PC2: version " + std::to_string(c.version) + ", this reader knows 1");
  if (c.vertices < 0 || c.frames < 0) throw std::runtime_error("PC2: a negative vertex or frame count");
  if (!std::isfinite(c.start) || !std::isfinite(c.sampling) || c.sampling <= 0)
    throw std::runtime_error("PC2: start frame or sampling is not a positive finite number");
  // Both counts < 2^31: their product × 12 < 2^66 would overflow, so compare by division.
  const std::uint64_t body = b.size() - kHeader, perFrame = std::uint64_t(c.vertices) * 12;
  if (perFrame == 0 ? body != 0 : (body % perFrame != 0 || body / perFrame != std::uint64_t(c.frames)))
    throw std::runtime_error("PC2: " + std::to_string(body) + " bytes of positions, the header announces " +
                             std::to_string(c.frames) + " frames of " + std::to_string(c.vertices) + " vertices");
  c.xyz.resize(std::size_t(body / 4));
  for (std::size_t k = 0; k < c.xyz.size(); ++k) {
    c.xyz[k] = f32(kHeader + 4 * k);
    if (!std::isfinite(c.xyz[k]))
      throw std::runtime_error("PC2: position " + std::to_string(k / 3) + " of the cache is not finite");
  }
  return c;
}

}  // namespace fc::testing
