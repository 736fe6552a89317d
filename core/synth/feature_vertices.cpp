#include "core/synth/feature_vertices.h"

#include "core/features/feature_points.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <stdexcept>

namespace fc {

std::vector<FeatureVertex> featureVertices(const std::filesystem::path& file, int vertexCount) {
  std::vector<FeatureVertex> out;
  if (!std::filesystem::exists(file)) return out;
  std::ifstream in(file);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  if (!j.contains("landmarks") || !j["landmarks"].is_object())
    throw std::runtime_error(file.string() + ": no \"landmarks\" object");
  const auto& lm = j["landmarks"];
  for (const FeaturePointDef& def : extendedFeaturePoints()) {
    if (!lm.contains(def.landmarkKey)) continue;
    const auto& v = lm[def.landmarkKey];
    if (!v.is_number_integer() || v.get<int>() < 0 || v.get<int>() >= vertexCount)
      throw std::runtime_error(file.string() + ": landmarks." + def.landmarkKey + " is not a vertex index");
    out.push_back({def.name, v.get<int>()});
  }
  return out;
}

}  // namespace fc
