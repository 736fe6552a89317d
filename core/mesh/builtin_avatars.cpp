#include "core/mesh/builtin_avatars.h"

#include <cstdlib>
#include <system_error>

#ifndef FC_SOURCE_RESOURCE_DIR
#error "FC_SOURCE_RESOURCE_DIR must be defined by the build"
#endif

namespace fc {

std::filesystem::path resourceDir() {
  if (const char* env = std::getenv("FC_RESOURCE_DIR"); env && *env) return env;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = exe.parent_path().parent_path() / "share" / "facecloner";
    if (std::filesystem::is_directory(installed / "avatars", ec)) return installed;
  }
  return FC_SOURCE_RESOURCE_DIR;
}

std::filesystem::path builtinAvatarPath(const std::string& name) {
  const auto dir = resourceDir() / "avatars" / name;
  if (name == "suzanne") return dir / "suzanne.obj";
  return dir / (name + ".obj");
}

}  // namespace fc
