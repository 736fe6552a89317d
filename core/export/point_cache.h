#pragma once
// A take as a PC2 point cache (Blender's Mesh Cache modifier, 3ds Max, Maya's importers): the
// deformed and posed avatar's every vertex per take frame, so the positions are exact whatever
// made them. Layout: "POINTCACHE2\0", int32 version 1, int32 vertex count, float start frame,
// float sampling, int32 frame count, then float32 x y z per vertex per frame, little-endian.
// One sample per take frame (start 0, sampling 1): a reader plays it at its own frame rate.
// The vertex order is the mesh's; the rest mesh is written beside it as OBJ in that order
// (writeRestObj), for tools that need a mesh to put the cache on.
#include "core/export/take.h"
#include "core/mesh/avatar_mesh.h"
#include "core/rig/rbf_deformer.h"

#include <filesystem>

namespace fc {

// The avatar of one take frame: rest + W·d, then the head's rigid transform (mesh frame).
PositionsF posedTakeFrame(const TakeFrame& f, const RbfDeformer& deformer);

// Atomic. Throws std::runtime_error or AtomicWriteError.
void writeTakePc2(const Take& take, const RbfDeformer& deformer, const std::filesystem::path& path);
// The rest avatar as OBJ (with its UVs and material when it has them), vertex order kept.
void writeRestObj(const AvatarMesh& mesh, const std::filesystem::path& path);

}  // namespace fc
