#pragma once
// The default avatar and its seeded rig, loaded once per test binary.
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/update_rig.h"

#include <filesystem>

namespace fc::test {

inline std::filesystem::path defaultAvatarPath() {
  return std::filesystem::path(FC_SOURCE_RESOURCE_DIR) / "avatars" / "astronaut_face" / "astronaut_face.obj";
}

inline const AvatarMesh& defaultAvatar() {
  static const AvatarMesh mesh = loadAvatarMesh(defaultAvatarPath());
  return mesh;
}

inline const std::vector<Correspondence>& defaultCorrespondences() {
  static const auto corr = seedCorrespondences(defaultAvatar().vertexCount(), landmarksPathFor(defaultAvatarPath()));
  return corr;
}

inline Rig defaultRig(WidthRule rule = WidthRule::MahalanobisLength, KMeansOptions km = {}) {
  return makeRig(defaultAvatar(), "astronaut_face.obj", defaultCorrespondences(), rule, km);
}

}  // namespace fc::test
