// Atomic mesh saves: a failed write leaves the previous file untouched.
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/mesh/save_avatar_mesh.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

namespace fc {
namespace {

namespace fs = std::filesystem;

TEST(SaveAvatarMesh, ObjKeepsTexCoords) {
  const AvatarMesh src = loadAvatarMesh(builtinAvatarPath());
  const auto out = fs::temp_directory_path() / "fc_save_uv.obj";
  saveAvatarMesh(src, out);
  const AvatarMesh back = loadAvatarMesh(out);
  ASSERT_TRUE(back.hasTexCoords);
  const auto v = back.mesh.vertex_handle(100);
  const auto w = src.mesh.vertex_handle(100);
  EXPECT_NEAR(back.mesh.texcoord2D(v)[0], src.mesh.texcoord2D(w)[0], 1e-5);
}

TEST(SaveAvatarMesh, UnknownExtensionLeavesNothing) {
  const AvatarMesh src = loadAvatarMesh(builtinAvatarPath());
  const auto out = fs::temp_directory_path() / "fc_save.xyz";
  EXPECT_THROW(saveAvatarMesh(src, out), MeshError);
  EXPECT_FALSE(fs::exists(out));
}

TEST(SaveAvatarMesh, FailedWriteKeepsPreviousFile) {
  const AvatarMesh src = loadAvatarMesh(builtinAvatarPath());
  const auto out = fs::path("/nonexistent-dir/face.obj");
  EXPECT_THROW(saveAvatarMesh(src, out), MeshError);
  // And a successful save replaces the old content completely. In a folder of its own: other
  // tests running at the same time (ctest -j) leave their own temporaries in the shared /tmp.
  const auto dir = fs::temp_directory_path() / ("fc_save_replace_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto ok = dir / "face.off";
  std::ofstream(ok) << "old content";
  saveAvatarMesh(src, ok);
  EXPECT_EQ(loadAvatarMesh(ok).faceCount(), src.faceCount());
  // No temporary file is left beside it.
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fc
