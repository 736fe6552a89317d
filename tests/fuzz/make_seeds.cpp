// Writes the generated part of the seed corpora (the binary formats, and rigs that are valid
// by construction) into corpus/: `fuzz_make_seeds <tests/fuzz/corpus>`. Re-run after a change
// of file format; the hand-written text seeds beside them are kept as they are.
// A fuzzer starts far deeper from a small valid file than from nothing: the header checks
// of PLY/OM and the rig's cross-field rules are otherwise hard to get past at random.
#include "core/mesh/avatar_mesh.h"
#include "core/rig/rig_io.h"
#include "core/rig/update_rig.h"
#include "tests/fuzz/octahedron.h"

#include <iostream>

namespace {

namespace fs = std::filesystem;

bool write(const fc::AvatarMesh& m, const fs::path& p, OpenMesh::IO::Options opt) {
  fs::create_directories(p.parent_path());
  if (OpenMesh::IO::write_mesh(m.mesh, p.string(), opt)) return true;
  std::cerr << "cannot write " << p << "\n";
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_seeds <tests/fuzz/corpus>\n";
    return 2;
  }
  const fs::path dir = argv[1];
  const auto m = fc::fuzz::octahedron();
  using O = OpenMesh::IO::Options;
  bool ok = write(m, dir / "fuzz_mesh_ply" / "octahedron_binary.ply", O(O::Binary) + O::VertexTexCoord) &&
            write(m, dir / "fuzz_mesh_ply" / "octahedron_ascii.ply", O(O::VertexTexCoord)) &&
            write(m, dir / "fuzz_mesh_ply" / "octahedron_be.ply", O(O::Binary) + O::MSB) &&
            write(m, dir / "fuzz_mesh_stl" / "octahedron_binary.stl", O(O::Binary)) &&
            write(m, dir / "fuzz_mesh_stl" / "octahedron_ascii.stl", O()) &&
            write(m, dir / "fuzz_mesh_off" / "octahedron_binary.off", O(O::Binary)) &&
            write(m, dir / "fuzz_mesh_om" / "octahedron.om", O(O::VertexTexCoord)) &&
            write(m, dir / "fuzz_mesh_om" / "octahedron_plain.om", O());

  // Rigs on the octahedron: one per width rule family, one with overrides and an affine term.
  const std::vector<fc::Correspondence> corr{{0, 0}, {3, 1}, {8, 4}};
  int n = 0;
  for (auto rule : {fc::WidthRule::MahalanobisLength, fc::WidthRule::MahalanobisAnisotropic, fc::WidthRule::Constant}) {
    fc::Rig rig = fc::makeRig(m, "octahedron.obj", corr, rule);
    if (n == 2) {
      rig.overrides[1] = 0.75;
      rig.rbf.polynomialDegree = 1;
      rig.clustering.pinCentres = true;
    }
    fs::create_directories(dir / "fuzz_rig_json");
    fc::writeRig(rig, dir / "fuzz_rig_json" / ("octahedron_" + std::to_string(n++) + ".rig.json"));
  }
  return ok ? 0 : 1;
}
