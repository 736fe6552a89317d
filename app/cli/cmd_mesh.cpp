// `facecloner mesh info <file>`: load a mesh the way the studio does and describe it.
#include "app/cli/args.h"
#include "app/cli/command.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"

#include <iostream>

namespace fc::cli {
namespace {

const char* kUsage =
    "usage: facecloner mesh info [<mesh>]\n\n"
    "Load a mesh (OBJ with MTL texture, PLY, OFF, STL, OM) and print its vertex and face\n"
    "counts, bounds and texture. Without a file, the built-in default avatar is used.\n";

int runMesh(const std::vector<std::string>& argv) {
  Args args(argv, {});
  if (args.positional().empty() || args.positional()[0] != "info") throw UsageError("expected 'info'");
  const auto path = args.positional().size() > 1 ? std::filesystem::path(args.positional()[1]) : builtinAvatarPath();
  const AvatarMesh m = loadAvatarMesh(path);
  const auto b = m.bounds();
  std::cout << "file:      " << m.sourcePath.string() << "\n"
            << "vertices:  " << m.vertexCount() << "\n"
            << "faces:     " << m.faceCount() << "\n"
            << "bounds:    [" << b.min().transpose() << "] .. [" << b.max().transpose() << "]\n"
            << "texcoords: " << (m.hasTexCoords ? "yes" : "no") << "\n"
            << "texture:   " << (m.texturePath.empty() ? "(none)" : m.texturePath.string()) << "\n";
  return kExitOk;
}

RegisterCommand reg{{"mesh", "load a mesh and describe it", kUsage, runMesh}};

}  // namespace
}  // namespace fc::cli
