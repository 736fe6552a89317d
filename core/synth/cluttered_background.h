#pragma once
// The cluttered procedural background behind the synthetic head: a room-like mess of
// overlapping shapes, stripes and texture, so a tracker cannot lean on a flat backdrop.
// Seeded: the same seed and size give the identical image on every machine (cv::RNG).

#include <opencv2/core.hpp>

#include <cstdint>

namespace fc {

cv::Mat clutteredBackground(cv::Size size, std::uint64_t seed);

}  // namespace fc
