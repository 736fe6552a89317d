#include "core/rig/seed_correspondences.h"

#include "core/features/feature_points.h"
#include "core/rig/rig_error.h"

#include <fstream>
#include <set>

namespace fc {

std::vector<Correspondence> seedCorrespondences(int vertexCount, const nlohmann::json& j, bool includeEyelids) {
  if (!j.is_object() || !j.contains("landmarks")) throw RigError("landmarks", "missing (expected an object)");
  const auto& lm = j.at("landmarks");
  if (!lm.is_object()) throw RigError("landmarks", "expected an object of name → vertex index");
  const auto& defs = extendedFeaturePoints();
  std::vector<Correspondence> out;
  std::set<int> used;
  for (int f = 0; f < int(defs.size()); ++f) {
    const bool major = f < kMajorFeatureCount;
    if (!major && !includeEyelids) break;
    const std::string field = std::string("landmarks.") + defs[f].landmarkKey;
    if (!lm.contains(defs[f].landmarkKey)) {
      if (major) throw RigError(field, std::string("missing (") + defs[f].label + ", MPEG-4 " + defs[f].mpeg4Id + ")");
      continue;
    }
    const auto& v = lm.at(defs[f].landmarkKey);
    if (!v.is_number_integer()) throw RigError(field, "expected an integer vertex index, got " + std::string(v.type_name()));
    const long long idx = v.get<long long>();
    if (idx < 0 || idx >= vertexCount)
      throw RigError(field, "vertex " + std::to_string(idx) + " is not in the mesh (0.." + std::to_string(vertexCount - 1) + ")");
    if (!used.insert(int(idx)).second)
      throw RigError(field, "vertex " + std::to_string(idx) + " is already used by another feature point");
    out.push_back({f, int(idx)});
  }
  return out;
}

std::vector<Correspondence> seedCorrespondences(int vertexCount, const std::filesystem::path& file, bool includeEyelids) {
  std::ifstream in(file);
  if (!in) throw RigError("", "cannot open landmarks file", file.string());
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw RigError("", std::string("not valid JSON (") + e.what() + ")", file.string());
  }
  try {
    return seedCorrespondences(vertexCount, j, includeEyelids);
  } catch (const RigError& e) {
    throw e.inFile(file.string());
  }
}

std::filesystem::path landmarksPathFor(const std::filesystem::path& meshPath) {
  return meshPath.parent_path() / "landmarks.json";
}

}  // namespace fc
