#include "core/export/take.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fc {
namespace {

// A float widened to double prints as 0.10000000149011612; its own 7-9 significant digits
// read back to the same float and keep a take's lines short.
double shortest(float v) {
  char buf[32];
  for (int digits = 6; digits <= 9; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, double(v));
    if (std::strtof(buf, nullptr) == v) break;
  }
  return std::strtod(buf, nullptr);
}
double shortest(double v) { return v; }

template <typename M>
nlohmann::json rows(const M& m) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) a.push_back({shortest(m(i, 0)), shortest(m(i, 1)), shortest(m(i, 2))});
  return a;
}

template <typename M>
void readRows(const nlohmann::json& a, M& m, const std::string& field) {
  if (!a.is_array()) throw std::runtime_error("field '" + field + "' must be an array of [x, y, z]");
  m.resize(Eigen::Index(a.size()), 3);
  for (size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_array() || a[i].size() != 3)
      throw std::runtime_error("field '" + field + "[" + std::to_string(i) + "]' must be [x, y, z]");
    for (int c = 0; c < 3; ++c) {
      // anim.json writes non-finite δv as null; it drives nothing.
      const auto& v = a[i][size_t(c)];
      m(Eigen::Index(i), c) = v.is_null() ? 0 : v.get<typename M::Scalar>();
    }
  }
}

Eigen::Affine3d readMatrix(const nlohmann::json& m) {
  if (!m.is_array() || m.size() != 16) throw std::runtime_error("field 'avatar_transform' must hold 16 numbers");
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) t.matrix()(r, c) = m.at(size_t(4 * r + c)).get<double>();
  return t;
}

// A quaternion is a rotation only up to its length (a hand-edited or rounded take): any
// finite, non-zero one is normalised; a zero or non-finite one is no rotation (playback would
// drive the avatar with NaN; fuzz_take found both accepted by an earlier reader).
Eigen::Quaterniond readQuaternion(const nlohmann::json& q) {
  if (!q.is_array() || q.size() != 4) throw std::runtime_error("a pose rotation must be [w, x, y, z]");
  Eigen::Quaterniond r(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>());
  const double length = r.norm();
  if (!(length >= 1e-6 && std::isfinite(length)))
    throw std::runtime_error("field 'pose.q' is not a rotation (length " + std::to_string(length) + ")");
  return r.normalized();
}

// JSON has no NaN, but 1e400 parses as infinity, and playback would drive the avatar with it.
void checkFinite(const TakeFrame& f, size_t index) {
  if (!std::isfinite(f.timeSec) || !f.pose.translation.allFinite() || !f.avatarTransform.matrix().allFinite() ||
      !f.displacements.allFinite() || !f.dv.allFinite())
    throw std::runtime_error("frame " + std::to_string(index) + ": a number is not finite");
}

Eigen::Vector3d readVector(const nlohmann::json& t) {
  if (!t.is_array() || t.size() != 3) throw std::runtime_error("a pose translation must be [x, y, z]");
  return {t[0].get<double>(), t[1].get<double>(), t[2].get<double>()};
}

// The studio's layout.
Take fromTakeDocument(const nlohmann::json& j) {
  if (j.value("version", 0) != 1) throw std::runtime_error("field 'version': only version 1 is known");
  Take t;
  t.meshHash = j.at("mesh_hash").get<std::string>();
  t.featureCount = j.at("features").get<int>();
  for (const auto& o : j.at("frames")) {
    TakeFrame f;
    f.timeSec = o.at("t").get<double>();
    f.status = o.at("status").get<std::string>();
    f.pose.rotation = readQuaternion(o.at("pose").at("q"));
    f.pose.translation = readVector(o.at("pose").at("t"));
    f.avatarTransform = readMatrix(o.at("avatar_transform"));
    readRows(o.at("displacements"), f.displacements, "displacements");
    if (f.displacements.rows() != t.featureCount)
      throw std::runtime_error("field 'displacements': expected " + std::to_string(t.featureCount) + " rows");
    readRows(o.at("dv"), f.dv, "dv");
    checkFinite(f, t.frames.size());
    t.frames.push_back(std::move(f));
  }
  return t;
}

// `facecloner clone`'s anim.json (CloneRecorder::frameJson).
Take fromAnimation(const nlohmann::json& j) {
  Take t;
  t.meshHash = j.value("mesh_hash", "");
  t.featureCount = -1;
  for (const auto& o : j.at("frames")) {
    if (!o.contains("displacements") || !o.contains("avatar_transform"))
      throw std::runtime_error("frames without 'displacements' and 'avatar_transform' (an anim.json of an older "
                               "facecloner): run facecloner clone again");
    TakeFrame f;
    f.timeSec = o.at("time").get<double>();
    f.status = o.value("track_status", "tracked");
    f.pose.rotation = readQuaternion(o.at("pose").at("rotation"));
    f.pose.translation = readVector(o.at("pose").at("translation"));
    f.avatarTransform = readMatrix(o.at("avatar_transform"));
    readRows(o.at("displacements"), f.displacements, "displacements");
    if (t.featureCount < 0) t.featureCount = int(f.displacements.rows());
    if (f.displacements.rows() != t.featureCount)
      throw std::runtime_error("field 'displacements': every frame must have " + std::to_string(t.featureCount) + " rows");
    readRows(o.at("dv"), f.dv, "dv");
    checkFinite(f, t.frames.size());
    t.frames.push_back(std::move(f));
  }
  if (t.featureCount < 0) t.featureCount = 0;
  return t;
}

}  // namespace

namespace {

nlohmann::json takeHeader(const Take& take) {
  nlohmann::json j;
  j["format"] = "facecloner-take";
  j["version"] = 1;
  j["mesh_hash"] = take.meshHash;
  j["features"] = take.featureCount;
  return j;
}

nlohmann::json frameToJson(const TakeFrame& f) {
  nlohmann::json o;
  o["t"] = f.timeSec;
  o["status"] = f.status;
  const auto& q = f.pose.rotation;
  o["pose"] = {{"q", {q.w(), q.x(), q.y(), q.z()}},
               {"t", {f.pose.translation.x(), f.pose.translation.y(), f.pose.translation.z()}}};
  nlohmann::json m = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m.push_back(f.avatarTransform.matrix()(r, c));
  o["avatar_transform"] = m;
  o["displacements"] = rows(f.displacements);
  o["dv"] = rows(f.dv);
  return o;
}

}  // namespace

nlohmann::json takeToJson(const Take& take) {
  nlohmann::json j = takeHeader(take);
  nlohmann::json frames = nlohmann::json::array();
  for (const TakeFrame& f : take.frames) frames.push_back(frameToJson(f));
  j["frames"] = frames;
  return j;
}

std::string takeToText(const Take& take) {
  // One line per frame (a 123-frame take pretty-printed was 24,000 lines of one number each).
  std::string text = takeHeader(take).dump();
  text.pop_back();  // the closing brace: the frames follow
  text += ",\n\"frames\": [";
  bool first = true;
  for (const TakeFrame& f : take.frames) {
    text += (first ? "\n" : ",\n") + frameToJson(f).dump();
    first = false;
  }
  text += "\n]}\n";
  return text;
}

Take takeFromJson(const nlohmann::json& j) {
  try {
    if (!j.is_object()) throw std::runtime_error("not a take (a JSON object expected)");
    if (j.value("format", "") == "facecloner-take") return fromTakeDocument(j);
    if (j.contains("frames") && !j.contains("format")) return fromAnimation(j);
    throw std::runtime_error("field 'format' must be \"facecloner-take\" (or the file an anim.json of facecloner clone)");
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(e.what());
  }
}

Take readTakeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ss.str());
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": not JSON (" + e.what() + ")");
  }
  try {
    return takeFromJson(j);
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

void checkTakeMatchesRig(const Take& take, const std::string& rigMeshHash, int rigFeatureCount) {
  if (!take.meshHash.empty() && take.meshHash != rigMeshHash)
    throw std::runtime_error("the take was recorded on another mesh (mesh hash " + take.meshHash + ", the rig's is " +
                             rigMeshHash + "): export it with the rig it was recorded with");
  if (take.featureCount != rigFeatureCount)
    throw std::runtime_error("the take drives " + std::to_string(take.featureCount) + " centres, the rig has " +
                             std::to_string(rigFeatureCount) + ": export it with the rig it was recorded with");
  for (const auto& f : take.frames)
    if (f.displacements.rows() != rigFeatureCount) throw std::runtime_error("a take frame lacks displacements");
  if (take.frames.empty()) throw std::runtime_error("the take has no frames");
}

}  // namespace fc
