#include "core/rig/rig_io.h"

#include "core/features/feature_points.h"
#include "core/mesh/atomic_file.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/check_rig.h"
#include "core/rig/rig_error.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <fstream>
#include <random>

namespace fc {
namespace {

using nlohmann::json;
constexpr const char* kFormat = "facecloner-rig";

// Typed access that names the field on failure (nlohmann's own messages do not).
const json& member(const json& obj, const char* key, const std::string& path) {
  const std::string field = path.empty() ? key : path + "." + key;
  if (!obj.is_object()) throw RigError(path.empty() ? "(top level)" : path, "expected an object");
  auto it = obj.find(key);
  if (it == obj.end()) throw RigError(field, "missing");
  return *it;
}
std::string join(const std::string& path, const char* key) { return path.empty() ? key : path + "." + key; }
std::string index(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

long long asInt(const json& j, const std::string& field) {
  if (!j.is_number_integer()) throw RigError(field, std::string("expected an integer, got ") + j.type_name());
  // Above 2^63 nlohmann stores it unsigned, and get<long long> would wrap it (2^64-1 → -1, a valid label).
  if (j.is_number_unsigned() && j.get<std::uint64_t>() > std::uint64_t(std::numeric_limits<long long>::max()))
    throw RigError(field, j.dump() + " is out of range");
  return j.get<long long>();
}
double asNumber(const json& j, const std::string& field) {
  if (!j.is_number()) throw RigError(field, std::string("expected a number, got ") + j.type_name());
  const double d = j.get<double>();
  if (!std::isfinite(d)) throw RigError(field, "not a finite number");
  return d;
}
std::string asString(const json& j, const std::string& field) {
  if (!j.is_string()) throw RigError(field, std::string("expected a string, got ") + j.type_name());
  return j.get<std::string>();
}
bool asBool(const json& j, const std::string& field) {
  if (!j.is_boolean()) throw RigError(field, std::string("expected true or false, got ") + j.type_name());
  return j.get<bool>();
}
const json& asArray(const json& j, const std::string& field) {
  if (!j.is_array()) throw RigError(field, std::string("expected an array, got ") + j.type_name());
  return j;
}
int intIn(const json& j, const std::string& field, long long lo, long long hi) {
  const long long v = asInt(j, field);
  if (v < lo || v > hi)
    throw RigError(field, std::to_string(v) + " is out of range " + std::to_string(lo) + ".." + std::to_string(hi));
  return int(v);
}
WidthRule asRule(const json& j, const std::string& field) {
  const std::string s = asString(j, field);
  auto r = parseWidthRule(s);
  if (!r) throw RigError(field, "unknown width rule '" + s + "'");
  return *r;
}

}  // namespace

nlohmann::ordered_json rigToJson(const Rig& rig) {
  using json = nlohmann::ordered_json;
  json j;
  j["format"] = kFormat;
  j["version"] = Rig::kFormatVersion;
  j["mesh"] = {{"path", rig.mesh.path}};
  if (!rig.mesh.absolutePath.empty()) j["mesh"]["absolute_path"] = rig.mesh.absolutePath;
  j["mesh"]["hash"] = rig.mesh.hash;
  j["mesh"]["vertices"] = rig.mesh.vertexCount;
  json corr = json::array();
  for (const auto& c : rig.correspondences) {
    const auto& d = extendedFeaturePoints().at(size_t(c.feature));
    corr.push_back({{"feature", d.name}, {"mpeg4", d.mpeg4Id}, {"vertex", c.vertex}});
  }
  j["correspondences"] = corr;
  const auto& k = rig.clustering;
  j["clusters"] = {{"kmeans",
                    {{"max_iterations", k.maxIterations}, {"tolerance", k.tolerance}, {"pin_centres", k.pinCentres},
                     {"influence_radius", k.influenceRadius}, {"seed", k.seed}, {"sample_size", k.sampleSize}}},
                   {"labels", rig.labels()}};
  json widths = json::array();
  for (const auto& w : rig.widths) {
    json e = {{"sigma", w.sigma}, {"rule", widthRuleName(w.rule)}};
    if (!w.metric.isIdentity(0)) {
      json m = json::array();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m.push_back(w.metric(r, c));
      e["metric"] = m;
    }
    widths.push_back(e);
  }
  json overrides = json::array();
  for (const auto& [c, s] : rig.overrides) overrides.push_back({{"cluster", c}, {"sigma", s}});
  j["widths"] = {{"rule", widthRuleName(rig.widthRule)},
                 {"constant_sigma", rig.widthOptions.constantSigma},
                 {"eigen_floor", rig.widthOptions.eigenFloor},
                 {"clusters", widths},
                 {"overrides", overrides}};
  j["rbf"] = {{"polynomial_degree", rig.rbf.polynomialDegree}, {"condition_limit", rig.rbf.conditionLimit}};
  return j;
}

Rig rigFromJson(const json& j) {
  if (!j.is_object()) throw RigError("(top level)", "expected a JSON object");
  const std::string format = asString(member(j, "format", ""), "format");
  if (format != kFormat) throw RigError("format", "'" + format + "' is not a facecloner rig");
  const long long version = asInt(member(j, "version", ""), "version");
  if (version != Rig::kFormatVersion)
    throw RigError("version", "unknown version " + std::to_string(version) + " (this build reads version " +
                                  std::to_string(Rig::kFormatVersion) + ")");
  Rig rig;
  const json& mesh = member(j, "mesh", "");
  rig.mesh.path = asString(member(mesh, "path", "mesh"), "mesh.path");
  if (mesh.is_object() && mesh.contains("absolute_path"))
    rig.mesh.absolutePath = asString(mesh["absolute_path"], "mesh.absolute_path");
  rig.mesh.hash = asString(member(mesh, "hash", "mesh"), "mesh.hash");
  rig.mesh.vertexCount = intIn(member(mesh, "vertices", "mesh"), "mesh.vertices", 1, 1LL << 30);
  const int n = rig.mesh.vertexCount;

  const json& corr = asArray(member(j, "correspondences", ""), "correspondences");
  for (size_t i = 0; i < corr.size(); ++i) {
    const std::string p = index("correspondences", i);
    const std::string name = asString(member(corr[i], "feature", p), join(p, "feature"));
    auto f = findFeaturePoint(name);
    if (!f) throw RigError(join(p, "feature"), "unknown feature point '" + name + "'");
    rig.correspondences.push_back({*f, intIn(member(corr[i], "vertex", p), join(p, "vertex"), 0, n - 1)});
  }
  const int k = rig.featureCount();

  const json& clusters = member(j, "clusters", "");
  const json& km = member(clusters, "kmeans", "clusters");
  const std::string kp = "clusters.kmeans";
  rig.clustering.maxIterations = intIn(member(km, "max_iterations", kp), kp + ".max_iterations", 0, 1 << 20);
  rig.clustering.tolerance = asNumber(member(km, "tolerance", kp), kp + ".tolerance");
  rig.clustering.pinCentres = asBool(member(km, "pin_centres", kp), kp + ".pin_centres");
  rig.clustering.influenceRadius = asNumber(member(km, "influence_radius", kp), kp + ".influence_radius");
  {
    const json& s = member(km, "seed", kp);
    if (!s.is_number_integer() || (s.is_number_integer() && !s.is_number_unsigned() && s.get<long long>() < 0))
      throw RigError(kp + ".seed", "expected a non-negative integer");
    rig.clustering.seed = s.get<std::uint64_t>();
  }
  rig.clustering.sampleSize = intIn(member(km, "sample_size", kp), kp + ".sample_size", 0, 1 << 30);
  const json& labels = asArray(member(clusters, "labels", "clusters"), "clusters.labels");
  if (labels.size() != size_t(n))
    throw RigError("clusters.labels", std::to_string(labels.size()) + " labels for " + std::to_string(n) + " vertices");
  std::vector<int> lv(labels.size());
  for (size_t i = 0; i < labels.size(); ++i) lv[i] = intIn(labels[i], index("clusters.labels", i), -1, k - 1);
  rig.setLabels(std::move(lv));

  const json& widths = member(j, "widths", "");
  rig.widthRule = asRule(member(widths, "rule", "widths"), "widths.rule");
  if (rig.widthRule == WidthRule::Manual) throw RigError("widths.rule", "'manual' is only valid for an override");
  rig.widthOptions.constantSigma = asNumber(member(widths, "constant_sigma", "widths"), "widths.constant_sigma");
  rig.widthOptions.eigenFloor = asNumber(member(widths, "eigen_floor", "widths"), "widths.eigen_floor");
  const json& wc = asArray(member(widths, "clusters", "widths"), "widths.clusters");
  if (wc.size() != size_t(k))
    throw RigError("widths.clusters", std::to_string(wc.size()) + " widths for " + std::to_string(k) + " correspondences");
  for (size_t i = 0; i < wc.size(); ++i) {
    const std::string p = index("widths.clusters", i);
    ClusterWidth w;
    w.sigma = asNumber(member(wc[i], "sigma", p), join(p, "sigma"));
    w.rule = asRule(member(wc[i], "rule", p), join(p, "rule"));
    if (wc[i].contains("metric")) {
      const json& m = asArray(wc[i]["metric"], join(p, "metric"));
      if (m.size() != 9) throw RigError(join(p, "metric"), "expected 9 numbers (a row-major 3×3 matrix)");
      for (int e = 0; e < 9; ++e) w.metric(e / 3, e % 3) = asNumber(m[size_t(e)], index(join(p, "metric"), size_t(e)));
    }
    rig.widths.push_back(w);
  }
  const json& ov = asArray(member(widths, "overrides", "widths"), "widths.overrides");
  for (size_t i = 0; i < ov.size(); ++i) {
    const std::string p = index("widths.overrides", i);
    const int c = intIn(member(ov[i], "cluster", p), join(p, "cluster"), 0, k - 1);
    const double s = asNumber(member(ov[i], "sigma", p), join(p, "sigma"));
    if (!(s > 0)) throw RigError(join(p, "sigma"), "must be positive");
    if (!rig.overrides.emplace(c, s).second) throw RigError(join(p, "cluster"), "cluster " + std::to_string(c) + " is overridden twice");
  }

  const json& rbf = member(j, "rbf", "");
  rig.rbf.polynomialDegree = intIn(member(rbf, "polynomial_degree", "rbf"), "rbf.polynomial_degree", -1, 1);
  rig.rbf.conditionLimit = asNumber(member(rbf, "condition_limit", "rbf"), "rbf.condition_limit");

  checkRig(rig, n);  // the cross-field rules (duplicates, positive widths, ...)
  return rig;
}

Rig readRig(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw RigError("", "cannot open rig file", path.string());
  json j;
  try {
    in >> j;
  } catch (const json::parse_error& e) {
    // Say it in people's words; the parser's own text (with its exception id) goes last.
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    const bool cutOff = !ec && e.byte >= size;
    std::string what = e.what();
    if (const auto at = what.find("] "); what.rfind("[json.exception", 0) == 0 && at != std::string::npos) what = what.substr(at + 2);
    throw RigError("", cutOff ? "not valid JSON: the file ends before the rig does (cut off while it was written, or "
                                "truncated by a copy); open its .bak backup if there is one (" + what + ")"
                              : "not valid JSON at byte " + std::to_string(e.byte) + " (" + what + ")",
                   path.string());
  } catch (const json::exception& e) {
    throw RigError("", std::string("not valid JSON: ") + e.what(), path.string());
  }
  // operator>> stops after the first value: text after it means a damaged or concatenated file.
  if (!(in >> std::ws).eof()) throw RigError("", "not valid JSON: text after the end of the document", path.string());
  try {
    return rigFromJson(j);
  } catch (const RigError& e) {
    throw e.inFile(path.string());
  }
}

std::string rigToText(const Rig& rig) {
  auto j = rigToJson(rig);
  const std::string labels = j["clusters"]["labels"].dump();
  j["clusters"]["labels"] = "@labels@";
  std::string text = j.dump(1) + "\n";
  // rfind: the labels come after the only free-text field (mesh.path), so a path that
  // happens to contain the placeholder is never the one replaced.
  text.replace(text.rfind("\"@labels@\""), 10, labels);
  return text;
}

void writeRig(const Rig& rig, const std::filesystem::path& path) {
  const std::string text = rigToText(rig);
  try {
    writeFileAtomically(path, text);
  } catch (const AtomicWriteError& e) {
    throw RigError("", e.reason(), path.string());
  }
}

std::filesystem::path resolveRigMeshPath(const Rig& rig, const std::filesystem::path& rigPath) {
  const std::filesystem::path p(rig.mesh.path);
  const std::filesystem::path asWritten = p.is_absolute() ? p : rigPath.parent_path() / p;
  // Rig and mesh moved together: `path`. The rig alone moved: the absolute path it was saved
  // with. Both copied into one folder: the mesh's name beside the rig.
  std::error_code ec;
  if (std::filesystem::is_regular_file(asWritten, ec)) return asWritten;
  if (!rig.mesh.absolutePath.empty() && std::filesystem::is_regular_file(rig.mesh.absolutePath, ec))
    return rig.mesh.absolutePath;
  const auto beside = rigPath.parent_path() / p.filename();
  if (!p.filename().empty() && std::filesystem::is_regular_file(beside, ec)) return beside;
  return asWritten;  // missing everywhere: the error names the path as written
}

std::string rigMeshPathFor(const std::filesystem::path& meshPath, const std::filesystem::path& rigPath) {
  std::error_code ec;
  const auto mesh = std::filesystem::weakly_canonical(std::filesystem::absolute(meshPath), ec);
  const auto dir = std::filesystem::weakly_canonical(std::filesystem::absolute(rigPath).parent_path(), ec);
  if (ec) return std::filesystem::absolute(meshPath).string();
  const auto rel = mesh.lexically_relative(dir);
  const bool onlyRootShared = mesh.begin() != mesh.end() && dir.begin() != dir.end() &&
                              *std::next(mesh.begin()) != *std::next(dir.begin());
  return rel.empty() || onlyRootShared ? mesh.generic_string() : rel.generic_string();
}

AvatarMesh loadRigMesh(const Rig& rig, const std::filesystem::path& rigPath) {
  const AvatarMesh mesh = loadAvatarMesh(resolveRigMeshPath(rig, rigPath));
  try {
    checkRigMatchesMesh(rig, mesh);
  } catch (const RigError& e) {
    throw e.inFile(rigPath.string());
  }
  return mesh;
}

}  // namespace fc
