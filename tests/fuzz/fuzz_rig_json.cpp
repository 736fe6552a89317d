// libFuzzer target: arbitrary bytes as a rig file, through fc::rigFromJson.
// Contract checked: the parser either throws fc::RigError (naming a field) or returns a rig
// that passes checkRig and survives a write/read round trip unchanged. Any other exception
// (e.g. nlohmann::json::type_error from an unchecked access) escapes and is a finding.
#include "core/rig/check_rig.h"
#include "core/rig/rig_error.h"
#include "core/rig/rig_io.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Invalid JSON is readRig's business (it wraps the parse error); here only documents
  // that parse reach the rig reader, which is the code under test.
  const auto j = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return 0;
  fc::Rig rig;
  try {
    rig = fc::rigFromJson(j);
  } catch (const fc::RigError&) {
    return 0;
  }
  // Accepted: it must be a valid rig, and what we would write must read back the same.
  try {
    fc::checkRig(rig, rig.mesh.vertexCount);
    const fc::Rig back = fc::rigFromJson(nlohmann::json::parse(fc::rigToText(rig)));
    if (back != rig) {
      std::fprintf(stderr, "rig changed in a write/read round trip\n");
      std::abort();
    }
  } catch (const fc::RigError& e) {
    std::fprintf(stderr, "accepted rig fails on re-read: %s\n", e.what());
    std::abort();
  }
  return 0;
}
