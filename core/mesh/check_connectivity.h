#pragma once
#include "core/mesh/avatar_mesh.h"

#include <string>

namespace fc {

// What is wrong with a mesh's halfedge structure, or "" when it is sound: every halfedge's
// next/prev agree, stay in one face and chain head to tail, every face is a closed loop of
// three, every vertex's halfedge leaves it. OpenMesh's OM reader rebuilds this structure from
// indices stored in the file; garbage there gives loops that never close, and the first
// circulator (normals, rendering, K-means neighbours) would then spin forever or read wild.
std::string connectivityProblem(const TriMesh& mesh);

}  // namespace fc
