#include "ui/studio/take.h"

#include <QFile>
#include <QSaveFile>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>

#include <cmath>
#include <stdexcept>

namespace fc::ui {

TakeFrame takeFrameFrom(const ClonedFrame& f) {
  TakeFrame t;
  t.timeSec = f.timeSec;
  t.status = toString(f.trackStatus);
  t.pose = f.pose;
  t.avatarTransform = f.avatarTransform;
  t.displacements = f.avatarDisplacements;
  t.dv = f.dv;
  return t;
}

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
    if (!a[i].is_array() || a[i].size() != 3) throw std::runtime_error("field '" + field + "[" + std::to_string(i) + "]' must be [x, y, z]");
    for (int c = 0; c < 3; ++c) m(Eigen::Index(i), c) = a[i][size_t(c)].get<typename M::Scalar>();
  }
}

}  // namespace

void writeTake(const Take& take, const QString& path) {
  nlohmann::json j;
  j["format"] = "facecloner-take";
  j["version"] = 1;
  j["mesh_hash"] = take.meshHash;
  j["features"] = take.featureCount;
  // One line per frame (a 123-frame take was 24,000 lines of one number each).
  std::string text = j.dump();
  text.pop_back();  // the closing brace: the frames follow
  text += ",\n\"frames\": [";
  bool first = true;
  for (const TakeFrame& f : take.frames) {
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
    text += (first ? "\n" : ",\n") + o.dump();
    first = false;
  }
  text += "\n]}\n";
  // Atomic (the old take survives a failed write); QSaveFile, not core's helper: see file_backup.cpp.
  QSaveFile out(path);
  if (!out.open(QIODevice::WriteOnly)) throw std::runtime_error(path.toStdString() + ": " + out.errorString().toStdString());
  out.write(text.data(), qint64(text.size()));
  if (!out.commit()) throw std::runtime_error(path.toStdString() + ": " + out.errorString().toStdString());
}

Take readTake(const QString& path) {
  QFile in(path);
  if (!in.open(QIODevice::ReadOnly)) throw std::runtime_error(path.toStdString() + ": " + in.errorString().toStdString());
  const QByteArray bytes = in.readAll();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(bytes.constData(), bytes.constData() + bytes.size());
  } catch (const std::exception& e) {
    throw std::runtime_error(path.toStdString() + ": not JSON (" + e.what() + ")");
  }
  try {
    if (j.value("format", "") != "facecloner-take") throw std::runtime_error("field 'format' must be \"facecloner-take\"");
    if (j.value("version", 0) != 1) throw std::runtime_error("field 'version': only version 1 is known");
    Take t;
    t.meshHash = j.at("mesh_hash").get<std::string>();
    t.featureCount = j.at("features").get<int>();
    for (const auto& o : j.at("frames")) {
      TakeFrame f;
      f.timeSec = o.at("t").get<double>();
      f.status = o.at("status").get<std::string>();
      const auto& q = o.at("pose").at("q");
      const auto& tr = o.at("pose").at("t");
      f.pose.rotation = Eigen::Quaterniond(q.at(0).get<double>(), q.at(1).get<double>(), q.at(2).get<double>(), q.at(3).get<double>());
      f.pose.translation = {tr.at(0).get<double>(), tr.at(1).get<double>(), tr.at(2).get<double>()};
      const auto& m = o.at("avatar_transform");
      if (m.size() != 16) throw std::runtime_error("field 'avatar_transform' must hold 16 numbers");
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) f.avatarTransform.matrix()(r, c) = m.at(size_t(4 * r + c)).get<double>();
      readRows(o.at("displacements"), f.displacements, "displacements");
      if (f.displacements.rows() != t.featureCount) throw std::runtime_error("field 'displacements': expected " + std::to_string(t.featureCount) + " rows");
      readRows(o.at("dv"), f.dv, "dv");
      // JSON has no NaN, but 1e400 parses as infinity, and playback would drive the avatar
      // with it; a quaternion is a rotation only up to its length (a hand-edited or rounded
      // take), and none at all when it is zero (fuzz_take found both accepted).
      if (!std::isfinite(f.timeSec) || !f.pose.translation.allFinite() || !f.pose.rotation.coeffs().allFinite() ||
          !f.avatarTransform.matrix().allFinite() || !f.displacements.allFinite() || !f.dv.allFinite())
        throw std::runtime_error("frame " + std::to_string(t.frames.size()) + ": a number is not finite");
      const double qLength = f.pose.rotation.norm();
      if (!(qLength >= 1e-6 && std::isfinite(qLength)))
        throw std::runtime_error("frame " + std::to_string(t.frames.size()) + ": field 'pose.q' is not a rotation (length " +
                                 std::to_string(qLength) + ")");
      f.pose.rotation.normalize();
      t.frames.push_back(std::move(f));
    }
    return t;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.toStdString() + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path.toStdString() + ": " + e.what());
  }
}

}  // namespace fc::ui
