#pragma once
#include "core/mesh/avatar_mesh.h"

namespace fc {

// `levels` rounds of Loop subdivision (OpenMesh's Uniform::LoopT). Builds large meshes
// with the default avatar's shape for benchmarks and scaling tests: 468 vertices → ≈113k
// after 4 levels. Texture coordinates are not carried over.
AvatarMesh loopSubdivide(const AvatarMesh& mesh, int levels);

}  // namespace fc
