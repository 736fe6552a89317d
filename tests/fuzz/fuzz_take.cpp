// libFuzzer target: arbitrary bytes as a recorded take (the studio's Live ▸ Load take),
// through fc::ui::readTake (ui/studio/take.cpp, compiled in with Qt Core only). Contract:
// std::runtime_error naming the problem, or a take whose every frame has the declared number
// of displacement rows and only finite numbers, and a rotation that is a rotation (a zero or
// non-finite quaternion would drive the avatar with NaN on playback).
#include "tests/fuzz/fuzz_input_file.h"
#include "ui/studio/take.h"

#include <cmath>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = fc::fuzz::writeInput(data, size, ".take.json");
  fc::ui::Take take;
  try {
    take = fc::ui::readTake(QString::fromStdString(path.string()));
  } catch (const std::runtime_error&) {
    return 0;
  }
  for (const auto& f : take.frames) {
    if (f.displacements.rows() != take.featureCount) fc::fuzz::violated("readTake", "displacement rows differ from 'features'");
    if (!std::isfinite(f.timeSec) || !f.pose.translation.allFinite() || !f.pose.rotation.coeffs().allFinite() ||
        !f.avatarTransform.matrix().allFinite() || !f.displacements.allFinite() || !f.dv.allFinite())
      fc::fuzz::violated("readTake", "a non-finite number accepted");
    if (std::abs(f.pose.rotation.norm() - 1.0) > 1e-6) fc::fuzz::violated("readTake", "a quaternion that is not a rotation accepted");
  }
  return 0;
}
