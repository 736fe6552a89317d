#pragma once
#include "core/rig/rig.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <vector>

namespace fc {

// Correspondences from an avatar's landmarks.json ({"landmarks": {landmarkKey: vertex, ...}}):
// the 12 major points (all required), then the eyelid points present in the file (optional,
// only when includeEyelids). Order follows extendedFeaturePoints(). Throws RigError naming
// the field ("landmarks.mouth_corner_left") when a major point is missing, not an integer,
// or not a vertex of a mesh with vertexCount vertices, or when two points share a vertex.
std::vector<Correspondence> seedCorrespondences(int vertexCount, const nlohmann::json& landmarksJson,
                                                bool includeEyelids = true);

// Reads and parses the file first (RigError with field "" and the file name if it cannot).
std::vector<Correspondence> seedCorrespondences(int vertexCount, const std::filesystem::path& landmarksFile,
                                                bool includeEyelids = true);

// The landmarks.json that ships beside a built-in avatar's mesh file.
std::filesystem::path landmarksPathFor(const std::filesystem::path& meshPath);

}  // namespace fc
