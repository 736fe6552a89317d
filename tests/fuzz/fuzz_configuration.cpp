// libFuzzer target: arbitrary bytes as an exported configuration (the studio's File ▸ Import
// Configuration: fc::readRig on the file, then fc::checkRigMatchesMesh against the open
// avatar, here the seeds' octahedron). Unlike fuzz_rig_json it goes through the file reader
// (text after the document, encodings) and the mesh match. Contract: RigError, or a rig that
// passes checkRig for that mesh and whose labels all name vertices of it.
#include "core/rig/check_rig.h"
#include "core/rig/rig_error.h"
#include "core/rig/rig_io.h"
#include "tests/fuzz/fuzz_input_file.h"
#include "tests/fuzz/octahedron.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fc::AvatarMesh mesh = fc::fuzz::octahedron();
  const auto path = fc::fuzz::writeInput(data, size, ".rig.json");
  fc::Rig rig;
  try {
    rig = fc::readRig(path);
    fc::checkRigMatchesMesh(rig, mesh);
  } catch (const fc::RigError&) {
    return 0;
  }
  try {
    fc::checkRig(rig, mesh.vertexCount());
  } catch (const fc::RigError& e) {
    fc::fuzz::violated("readRig + checkRigMatchesMesh", std::string("accepted a rig checkRig refuses: ") + e.what());
  }
  if (rig.mesh.vertexCount != mesh.vertexCount())
    fc::fuzz::violated("checkRigMatchesMesh", "accepted a rig for another vertex count");
  return 0;
}
