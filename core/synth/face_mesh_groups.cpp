#include "core/synth/face_mesh_groups.h"

#include "core/mesh/builtin_avatars.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <stdexcept>

namespace fc {

const std::vector<int>& FaceMeshLandmarks::group(const std::string& name) const {
  const auto it = groups.find(name);
  if (it == groups.end()) throw std::out_of_range("FaceMesh landmarks have no group '" + name + "'");
  return it->second;
}

int FaceMeshLandmarks::landmark(const std::string& name) const {
  const auto it = landmarks.find(name);
  if (it == landmarks.end()) throw std::out_of_range("FaceMesh landmarks have no landmark '" + name + "'");
  return it->second;
}

FaceMeshLandmarks loadFaceMeshLandmarks(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  auto index = [&](const nlohmann::json& v, const std::string& what) {
    if (!v.is_number_integer() || v.get<int>() < 0 || v.get<int>() >= kFaceMeshVertexCount)
      throw std::runtime_error(file.string() + ": " + what + " is not a FaceMesh vertex index");
    return v.get<int>();
  };
  FaceMeshLandmarks out;
  if (j.contains("groups") && j["groups"].is_object())
    for (const auto& [name, list] : j["groups"].items()) {
      if (!list.is_array()) throw std::runtime_error(file.string() + ": groups." + name + " is not a list");
      for (const auto& v : list) out.groups[name].push_back(index(v, "groups." + name));
    }
  if (j.contains("landmarks") && j["landmarks"].is_object())
    for (const auto& [name, v] : j["landmarks"].items()) out.landmarks[name] = index(v, "landmarks." + name);
  return out;
}

const FaceMeshLandmarks& builtinFaceMeshLandmarks() {
  static const FaceMeshLandmarks lm =
      loadFaceMeshLandmarks(builtinAvatarPath("astronaut_face").parent_path() / "landmarks.json");
  return lm;
}

}  // namespace fc
