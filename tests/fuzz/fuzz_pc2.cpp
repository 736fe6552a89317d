// libFuzzer target: arbitrary bytes as a PC2 point cache, through the reader tests/export
// checks the take export's .pc2 with (tests/export/pc2_reader.h). Contract: std::runtime_error,
// or a cache whose header counts match its positions, all finite, version 1, sampling > 0.
// Seeds: takes on the octahedron exported by fc::exportTake (make_export_seeds.cpp).
#include "tests/export/pc2_reader.h"
#include "tests/fuzz/fuzz_input_file.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fc::testing::Pc2 c;
  try {
    c = fc::testing::readPc2(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const std::runtime_error&) {
    return 0;
  }
  if (c.version != 1 || c.vertices < 0 || c.frames < 0 || !(c.sampling > 0))
    fc::fuzz::violated("readPc2", "a header it should have refused");
  if (c.vertices > 0 && c.xyz.size() != std::size_t(c.frames) * std::size_t(c.vertices) * 3)
    fc::fuzz::violated("readPc2", "positions do not match the header's counts");
  if (c.xyz.size() * 4 != size - 32) fc::fuzz::violated("readPc2", "positions do not fill the file");
  for (float x : c.xyz)
    if (!std::isfinite(x)) fc::fuzz::violated("readPc2", "a non-finite position");
  if (c.frames > 0 && c.vertices > 0) (void)c.frame(c.frames - 1)[3 * std::size_t(c.vertices) - 1];
  return 0;
}
