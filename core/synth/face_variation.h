#pragma once
// Controlled variations of a population face (issue 16): face width, depth, nose length and
// jaw width by a factor (±15 % in the standard set), a darker or lighter skin tone, and
// glasses-like dark frames painted around the eyes. They widen a population of real faces
// along the axes a tracker's constants could silently depend on. Shape variations need the
// MediaPipe FaceMesh topology (468 vertices: the population's and the built-in avatar's) for
// the nose, mouth and chin landmarks; width and depth apply to any mesh.
//
// Hand-written: these are a few lines of geometry each, no library offers them.

#include "core/mesh/avatar_mesh.h"

#include <filesystem>
#include <string>
#include <vector>

namespace fc {

struct FaceVariation {
  std::string name = "none";
  double width = 1, depth = 1, noseLength = 1, jawWidth = 1;  // factors (1 = unchanged)
  double skinTone = 0;   // < 0 darker, > 0 lighter (−1 … 1: the texture's brightness × (1 + 0.45·tone))
  bool glasses = false;  // dark frames around both eyes and over the nose bridge
};

// none, wide, narrow, deep, flat, long_nose, short_nose, wide_jaw, narrow_jaw, dark_skin,
// light_skin, glasses.
const std::vector<FaceVariation>& standardFaceVariations();
const FaceVariation& faceVariation(const std::string& name);  // throws std::invalid_argument

// The varied copy of `face`. A texture change is written to workDir/<stem>_<variation>.png
// (created if needed) and the copy's texturePath points to it. Throws std::invalid_argument
// for a shape variation of a mesh that is not in MediaPipe topology, std::runtime_error when
// the texture cannot be read or written.
AvatarMesh applyFaceVariation(const AvatarMesh& face, const FaceVariation& variation,
                              const std::filesystem::path& workDir);

}  // namespace fc
