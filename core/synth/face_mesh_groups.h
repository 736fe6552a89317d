#pragma once
// The named vertex groups and landmarks of the MediaPipe FaceMesh topology (468 vertices), as
// an avatar's landmarks.json lists them ("groups": lipsUpperOuter, rightEyeUpper0, ...;
// "landmarks": eye_outer_corner_right → 33, ...). Every face in this topology shares the same
// indices, so the built-in astronaut's file serves any such face (the population faces of
// tests/data/population too). Used by the expression field and the mouth cavity.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace fc {

constexpr int kFaceMeshVertexCount = 468;

struct FaceMeshLandmarks {
  std::map<std::string, std::vector<int>> groups;
  std::map<std::string, int> landmarks;

  // The group's indices; throws std::out_of_range naming the group if the file lacks it.
  const std::vector<int>& group(const std::string& name) const;
  int landmark(const std::string& name) const;  // throws std::out_of_range naming it
};

// Reads "groups" and "landmarks" of a landmarks.json. Throws std::runtime_error (naming the
// file) if it cannot be read or an index is outside [0, kFaceMeshVertexCount).
FaceMeshLandmarks loadFaceMeshLandmarks(const std::filesystem::path& landmarksJson);

// The built-in astronaut's landmarks.json, read once.
const FaceMeshLandmarks& builtinFaceMeshLandmarks();

}  // namespace fc
