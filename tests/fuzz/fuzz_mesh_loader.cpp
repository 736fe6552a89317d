// libFuzzer target: arbitrary bytes as one mesh format, through fc::loadAvatarMesh.
// Built once per format (FC_FUZZ_MESH_EXT): the loader picks OpenMesh's reader from the
// file extension, so one binary per extension lets each corpus learn a single grammar.
// The loader's contract is checked, not only "no crash": it either throws fc::MeshError
// or returns a mesh with faces, in-range face vertices and finite positions. Any other
// exception escapes, and libFuzzer reports it as a crash.
#include "core/mesh/load_avatar_mesh.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#ifndef FC_FUZZ_MESH_EXT
#error "define FC_FUZZ_MESH_EXT (\".obj\", \".ply\", ...)"
#endif

namespace {

// The readers only take a path, so each input goes through a file. One per process,
// so parallel fuzzing jobs (-jobs=N) do not overwrite each other's input.
const std::filesystem::path& inputFile() {
  static const auto p = std::filesystem::temp_directory_path() /
                        ("fc_fuzz_mesh_" + std::to_string(::getpid()) + FC_FUZZ_MESH_EXT);
  return p;
}

void violated(const char* what) {
  std::fprintf(stderr, "loadAvatarMesh contract violated: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // OpenMesh logs every rejected line to std::cerr; at thousands of inputs a second that
  // would dominate the run and bury libFuzzer's own report.
  omerr().disable();
  omlog().disable();
  omout().disable();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(inputFile(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    const fc::AvatarMesh m = fc::loadAvatarMesh(inputFile());
    if (m.faceCount() == 0) violated("a mesh without faces was returned");
    for (auto v : m.mesh.vertices()) {
      const auto& p = m.mesh.point(v);
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) violated("non-finite position");
    }
    for (auto f : m.mesh.faces())
      for (auto v : m.mesh.fv_range(f))
        if (v.idx() < 0 || v.idx() >= m.vertexCount()) violated("face refers to a vertex outside the mesh");
  } catch (const fc::MeshError&) {
    // The one acceptable way to refuse an input.
  }
  return 0;
}
