#pragma once
// Which avatar vertices are the paper's feature points, so the harness can write their true
// image positions per frame (features.csv). Read from the avatar's landmarks.json through
// the shared feature table (core/features: landmarkKey), nothing else of the file.

#include <filesystem>
#include <string>
#include <vector>

namespace fc {

struct FeatureVertex {
  std::string name;  // FeaturePointDef::name (stable, snake_case)
  int vertex = -1;   // index into the avatar's vertices
};

// The extended feature points (12 major + 4 eyelid) that landmarks.json names, in
// extendedFeaturePoints() order; points it lacks are skipped. Empty if the file does not
// exist (Suzanne has none). Throws std::runtime_error if it exists but is malformed or names
// a vertex outside [0, vertexCount).
std::vector<FeatureVertex> featureVertices(const std::filesystem::path& landmarksJson, int vertexCount);

}  // namespace fc
