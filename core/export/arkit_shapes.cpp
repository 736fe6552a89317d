#include "core/export/arkit_shapes.h"

#include "core/features/feature_points.h"
#include "core/mesh/atomic_file.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace fc {
namespace {

int feature(const char* name) {
  const auto f = findFeaturePoint(name);
  if (!f) throw std::logic_error(std::string("arkit_shapes: no feature point ") + name);
  return *f;
}

// One feature's motion in the face's own words: out = away from the midline (+x for the
// subject's left side, −x for the right), up = −y, forward = toward the camera = −z.
struct Move {
  const char* point;
  double out, up, forward;
};

FeatureTable pattern(std::initializer_list<Move> moves) {
  FeatureTable t = zeroFeatureTable();
  for (const Move& m : moves) {
    const int f = feature(m.point);
    const std::string name = m.point;
    const double side = name.find("_left") != std::string::npos ? 1 : name.find("_right") != std::string::npos ? -1 : 0;
    // Midline points have no "out": their `out` is read as a motion toward the subject's left.
    t(f, 0) += side != 0 ? side * m.out : m.out;
    t(f, 1) += -m.up;
    t(f, 2) += -m.forward;
  }
  return t;
}

// The two sides of a one-sided pattern.
std::string side(const char* base, const char* which) { return std::string(base) + which; }

std::vector<ArkitPattern> makePatterns() {
  std::vector<ArkitPattern> p;
  auto add = [&](const char* shape, FeatureTable dv) {
    const int s = arkitShapeIndex(shape);
    if (s < 0) throw std::logic_error(std::string("arkit_shapes: no ARKit shape ") + shape);
    p.push_back({s, std::move(dv)});
  };
  // Amplitudes in IOD at full strength. Jaw: the lower lip drops 0.30 and goes back (the jaw
  // turns about the condyles), the corners follow by ≈ 0.4 and slide in, the upper lip lifts.
  add("jawOpen", pattern({{"lower_lip_outer_mid", 0, -0.30, -0.09},
                          {"mouth_corner_left", -0.02, -0.12, -0.015},
                          {"mouth_corner_right", -0.02, -0.12, -0.015},
                          {"upper_lip_outer_mid", 0, 0.025, 0}}));
  for (const char* s : {"_left", "_right"}) {
    const std::string corner = side("mouth_corner", s);
    const std::string arkitSide = std::string(s) == "_left" ? "Left" : "Right";
    const double toward = std::string(s) == "_left" ? 1 : -1;  // toward this side, for midline points
    // Smile: the corner goes out and up along the cheek, so a little forward too.
    add(("mouthSmile" + arkitSide).c_str(), pattern({{corner.c_str(), 0.06, 0.05, 0.02}}));
    // Stretch: the corner pulled sideways and a little down (platysma / risorius).
    add(("mouthStretch" + arkitSide).c_str(), pattern({{corner.c_str(), 0.06, -0.02, 0}}));
    // The whole mouth to one side: the near corner out, the far one in, the lips along.
    const std::string far = side("mouth_corner", std::string(s) == "_left" ? "_right" : "_left");
    add(std::string(std::string("mouth") + (arkitSide == "Left" ? "Left" : "Right")).c_str(),
        pattern({{corner.c_str(), 0.05, 0, 0},
                 {far.c_str(), -0.05, 0, 0},
                 {"upper_lip_outer_mid", toward * 0.05, 0, 0},
                 {"lower_lip_outer_mid", toward * 0.05, 0, 0}}));
    const std::string inner = side("eyebrow_inner", s), outer = side("eyebrow_outer", s);
    add(("browOuterUp" + arkitSide).c_str(), pattern({{outer.c_str(), 0, 0.075, 0}}));
    // Down: the whole brow lowers and its inner end is drawn in (corrugator).
    add(("browDown" + arkitSide).c_str(), pattern({{inner.c_str(), -0.02, -0.04, 0}, {outer.c_str(), 0, -0.04, 0}}));
    // Blink: the upper lid closes the lid gap, the lower lid rises a little to meet it.
    const std::string upperLid = side("upper_eyelid", s), lowerLid = side("lower_eyelid", s);
    add(("eyeBlink" + arkitSide).c_str(), pattern({{upperLid.c_str(), 0, -0.08, 0}, {lowerLid.c_str(), 0, 0.015, 0}}));
  }
  add("browInnerUp", pattern({{"eyebrow_inner_left", 0, 0.075, 0}, {"eyebrow_inner_right", 0, 0.075, 0}}));
  // Pucker: the lips forward and the mouth narrower; funnel: the same with the lips parted.
  add("mouthPucker", pattern({{"mouth_corner_left", -0.07, 0, 0.05},
                              {"mouth_corner_right", -0.07, 0, 0.05},
                              {"upper_lip_outer_mid", 0, 0, 0.06},
                              {"lower_lip_outer_mid", 0, 0, 0.06}}));
  add("mouthFunnel", pattern({{"mouth_corner_left", -0.05, 0, 0.02},
                              {"mouth_corner_right", -0.05, 0, 0.02},
                              {"upper_lip_outer_mid", 0, 0.04, 0.05},
                              {"lower_lip_outer_mid", 0, -0.05, 0.05}}));
  return p;
}

// Depth counts half in the fit: a single camera infers δv's z from the face prior and reads it
// least well, so shapes are told apart mostly by the image-plane motion.
constexpr double kAxisWeight[3] = {1.0, 1.0, 0.5};

// The fit's fixed parts: the patterns (the user's own where the calibration has them) as
// columns of one matrix, and its Gram matrix.
struct Fit {
  Eigen::MatrixXd B;    // (features·3) × shapes
  Eigen::MatrixXd BtB;  // shapes × shapes
  explicit Fit(const std::map<int, FeatureTable>& own = {}) {
    const auto& ps = arkitPatterns();
    const int nf = int(extendedFeaturePoints().size());
    B.resize(nf * 3, Eigen::Index(ps.size()));
    for (size_t s = 0; s < ps.size(); ++s) {
      const auto it = own.find(ps[s].shape);
      const FeatureTable& p = it != own.end() ? it->second : ps[s].dv;
      for (int f = 0; f < nf; ++f)
        for (int c = 0; c < 3; ++c) B(3 * f + c, Eigen::Index(s)) = f < p.rows() ? kAxisWeight[c] * p(f, c) : 0.0;
    }
    BtB = B.transpose() * B;
    // A user pattern that is all zero (a point the take never moved) must not make the
    // system singular: a tiny ridge keeps that shape at 0.
    BtB.diagonal().array() += 1e-9;
  }
};

const Fit& genericFit() {
  static const Fit f;
  return f;
}

}  // namespace

const std::array<const char*, kArkitShapeCount>& arkitShapeNames() {
  static const std::array<const char*, kArkitShapeCount> n = {
      "eyeBlinkLeft",     "eyeLookDownLeft",   "eyeLookInLeft",     "eyeLookOutLeft",    "eyeLookUpLeft",
      "eyeSquintLeft",    "eyeWideLeft",       "eyeBlinkRight",     "eyeLookDownRight",  "eyeLookInRight",
      "eyeLookOutRight",  "eyeLookUpRight",    "eyeSquintRight",    "eyeWideRight",      "jawForward",
      "jawRight",         "jawLeft",           "jawOpen",           "mouthClose",        "mouthFunnel",
      "mouthPucker",      "mouthRight",        "mouthLeft",         "mouthSmileLeft",    "mouthSmileRight",
      "mouthFrownLeft",   "mouthFrownRight",   "mouthDimpleLeft",   "mouthDimpleRight",  "mouthStretchLeft",
      "mouthStretchRight", "mouthRollLower",   "mouthRollUpper",    "mouthShrugLower",   "mouthShrugUpper",
      "mouthPressLeft",   "mouthPressRight",   "mouthLowerDownLeft", "mouthLowerDownRight", "mouthUpperUpLeft",
      "mouthUpperUpRight", "browDownLeft",     "browDownRight",     "browInnerUp",       "browOuterUpLeft",
      "browOuterUpRight", "cheekPuff",         "cheekSquintLeft",   "cheekSquintRight",  "noseSneerLeft",
      "noseSneerRight",   "tongueOut"};
  return n;
}

int arkitShapeIndex(const std::string& name) {
  const auto& n = arkitShapeNames();
  for (int i = 0; i < kArkitShapeCount; ++i)
    if (name == n[size_t(i)]) return i;
  return -1;
}

const std::vector<ArkitPattern>& arkitPatterns() {
  static const std::vector<ArkitPattern> p = makePatterns();
  return p;
}

ArkitWeights arkitRawWeights(const FeatureTable& dv, const ArkitCalibration& calibration) {
  std::optional<Fit> own;
  if (!calibration.patterns.empty()) own.emplace(calibration.patterns);
  const Fit& F = own ? *own : genericFit();
  const int nf = int(extendedFeaturePoints().size());
  Eigen::VectorXd d = Eigen::VectorXd::Zero(F.B.rows());
  for (int f = 0; f < nf && f < dv.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      const double v = dv(f, c) - (f < calibration.neutral.rows() ? calibration.neutral(f, c) : 0.0);
      d[3 * f + c] = std::isfinite(v) ? kAxisWeight[c] * v : 0.0;
    }
  // min ‖B w − d‖², w ≥ 0: projected coordinate descent. The problem is small (≈ 20 shapes)
  // and well conditioned except between near-twins (pucker/funnel), where sweeps converge
  // more slowly; 200 sweeps reach 1e-6 on the patterns themselves.
  const Eigen::VectorXd btd = F.B.transpose() * d;
  const Eigen::Index n = F.BtB.rows();
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  for (int sweep = 0; sweep < 200; ++sweep) {
    double change = 0;
    for (Eigen::Index s = 0; s < n; ++s) {
      const double g = F.BtB.row(s).dot(w) - btd[s];
      const double next = std::max(0.0, w[s] - g / F.BtB(s, s));
      change = std::max(change, std::abs(next - w[s]));
      w[s] = next;
    }
    if (change < 1e-7) break;
  }
  ArkitWeights out{};
  const auto& ps = arkitPatterns();
  for (size_t s = 0; s < ps.size(); ++s) out[size_t(ps[s].shape)] = float(w[Eigen::Index(s)]);
  return out;
}

ArkitWeights arkitWeights(const FeatureTable& dv, const ArkitCalibration& calibration) {
  ArkitWeights w = arkitRawWeights(dv, calibration);
  for (int s = 0; s < kArkitShapeCount; ++s) {
    const float r = calibration.range[size_t(s)] > 0 ? calibration.range[size_t(s)] : 1.0f;
    w[size_t(s)] = std::clamp(w[size_t(s)] / r, 0.0f, 1.0f);
  }
  return w;
}

ArkitCalibration calibrateArkit(const std::vector<FeatureTable>& neutralFrames,
                                const std::vector<FeatureTable>& motionFrames, float minRange, float maxGain) {
  ArkitCalibration c;
  for (const auto& f : neutralFrames) {
    FeatureTable clean = f.unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
    c.neutral += clean;
  }
  if (!neutralFrames.empty()) c.neutral /= double(neutralFrames.size());
  c.neutralFrames = int(neutralFrames.size());
  c.motionFrames = int(motionFrames.size());
  std::array<float, kArkitShapeCount> largest{};
  for (const auto& f : motionFrames) {
    const ArkitWeights w = arkitRawWeights(f, c);
    for (int s = 0; s < kArkitShapeCount; ++s) largest[size_t(s)] = std::max(largest[size_t(s)], w[size_t(s)]);
  }
  for (int s = 0; s < kArkitShapeCount; ++s)
    c.range[size_t(s)] = largest[size_t(s)] >= minRange ? std::max(largest[size_t(s)], 1.0f / maxGain) : 0.0f;
  return c;
}

const std::vector<std::string>& guidedExpressions() {
  static const std::vector<std::string> e = {"jaw_open", "smile", "brow_raise", "brow_down", "pucker", "blink"};
  return e;
}

ArkitCalibration calibrateArkitGuided(const std::vector<FeatureTable>& neutralFrames,
                                      const std::vector<std::pair<std::string, FeatureTable>>& expressionPeaks) {
  ArkitCalibration c = calibrateArkit(neutralFrames, {});
  const auto& defs = extendedFeaturePoints();
  auto has = [](const std::string& name, const char* part) { return name.find(part) != std::string::npos; };
  // The rows of `peak` (neutral removed) on the points `take` picks, each scaled by its factor.
  auto part = [&](const FeatureTable& peak, const std::function<double(const std::string&)>& take) {
    FeatureTable p = zeroFeatureTable();
    for (int f = 0; f < int(defs.size()) && f < peak.rows(); ++f) {
      const double k = take(defs[size_t(f)].name);
      if (k == 0) continue;
      for (int a = 0; a < 3; ++a) {
        const double v = peak(f, a) - c.neutral(f, a);
        p(f, a) = std::isfinite(v) ? k * v : 0.0;
      }
    }
    return p;
  };
  auto set = [&](const char* shape, FeatureTable p) { c.patterns[arkitShapeIndex(shape)] = std::move(p); };
  // Everything the user's face did during an expression belongs to its pattern, the tracker's
  // cross-talk on other points included (that is what makes it the user's own); a two-sided
  // expression is split by side, the midline points shared.
  const auto all = [](const std::string&) { return 1.0; };
  const auto sideOf = [&](const char* side) {
    return [&has, side](const std::string& n) {
      if (has(n, side)) return 1.0;
      return has(n, "_left") || has(n, "_right") ? 0.0 : 0.5;
    };
  };
  for (const auto& [name, peak] : expressionPeaks) {
    if (name == "jaw_open") set("jawOpen", part(peak, all));
    else if (name == "pucker") set("mouthPucker", part(peak, all));
    else if (name == "smile") {
      set("mouthSmileLeft", part(peak, sideOf("_left")));
      set("mouthSmileRight", part(peak, sideOf("_right")));
    } else if (name == "brow_raise") {
      // Three shapes share one expression: each brow point goes to its own shape, the rest of
      // the face to the inner one (the brows' centre).
      set("browInnerUp", part(peak, [&](const std::string& n) { return has(n, "eyebrow_outer") ? 0.0 : 1.0; }));
      set("browOuterUpLeft", part(peak, [&](const std::string& n) { return n == "eyebrow_outer_left" ? 1.0 : 0.0; }));
      set("browOuterUpRight", part(peak, [&](const std::string& n) { return n == "eyebrow_outer_right" ? 1.0 : 0.0; }));
    } else if (name == "brow_down") {
      set("browDownLeft", part(peak, sideOf("_left")));
      set("browDownRight", part(peak, sideOf("_right")));
    } else if (name == "blink") {
      set("eyeBlinkLeft", part(peak, sideOf("_left")));
      set("eyeBlinkRight", part(peak, sideOf("_right")));
    } else {
      throw std::invalid_argument("guided ARKit calibration: unknown expression '" + name + "'");
    }
  }
  c.motionFrames = int(expressionPeaks.size());
  return c;
}

nlohmann::json arkitCalibrationToJson(const ArkitCalibration& c) {
  nlohmann::json j;
  j["format"] = "facecloner-arkit-calibration";
  j["version"] = 1;
  j["neutral_frames"] = c.neutralFrames;
  j["motion_frames"] = c.motionFrames;
  nlohmann::json neutral = nlohmann::json::object();
  const auto& defs = extendedFeaturePoints();
  for (int f = 0; f < int(defs.size()) && f < c.neutral.rows(); ++f)
    neutral[defs[size_t(f)].name] = {c.neutral(f, 0), c.neutral(f, 1), c.neutral(f, 2)};
  j["neutral_dv"] = neutral;
  nlohmann::json range = nlohmann::json::object();
  for (int s = 0; s < kArkitShapeCount; ++s)
    if (c.range[size_t(s)] > 0) range[arkitShapeNames()[size_t(s)]] = c.range[size_t(s)];
  j["range"] = range;
  nlohmann::json patterns = nlohmann::json::object();
  for (const auto& [shape, p] : c.patterns) {
    nlohmann::json rows = nlohmann::json::object();
    for (int f = 0; f < int(defs.size()) && f < p.rows(); ++f)
      if (!p.row(f).isZero()) rows[defs[size_t(f)].name] = {p(f, 0), p(f, 1), p(f, 2)};
    patterns[arkitShapeNames()[size_t(shape)]] = rows;
  }
  if (!patterns.empty()) j["patterns"] = patterns;
  return j;
}

ArkitCalibration arkitCalibrationFromJson(const nlohmann::json& j) {
  try {
    if (!j.is_object() || j.value("format", "") != "facecloner-arkit-calibration")
      throw std::runtime_error("field 'format' must be \"facecloner-arkit-calibration\"");
    if (j.value("version", 0) != 1) throw std::runtime_error("field 'version': only version 1 is known");
    ArkitCalibration c;
    c.neutralFrames = j.value("neutral_frames", 0);
    c.motionFrames = j.value("motion_frames", 0);
    for (const auto& [name, v] : j.at("neutral_dv").items()) {
      const auto f = findFeaturePoint(name);
      if (!f) throw std::runtime_error("field 'neutral_dv." + name + "': unknown feature point");
      if (!v.is_array() || v.size() != 3) throw std::runtime_error("field 'neutral_dv." + name + "' must be [x, y, z]");
      for (int k = 0; k < 3; ++k) c.neutral(*f, k) = v[size_t(k)].get<double>();
    }
    for (const auto& [name, v] : j.at("range").items()) {
      const int s = arkitShapeIndex(name);
      if (s < 0) throw std::runtime_error("field 'range." + name + "': not an ARKit shape");
      const float r = v.get<float>();
      if (!(r > 0) || !std::isfinite(r)) throw std::runtime_error("field 'range." + name + "' must be positive");
      c.range[size_t(s)] = r;
    }
    if (j.contains("patterns"))
      for (const auto& [name, rows] : j.at("patterns").items()) {
        const int s = arkitShapeIndex(name);
        if (s < 0) throw std::runtime_error("field 'patterns." + name + "': not an ARKit shape");
        FeatureTable p = zeroFeatureTable();
        for (const auto& [point, v] : rows.items()) {
          const auto f = findFeaturePoint(point);
          if (!f || !v.is_array() || v.size() != 3)
            throw std::runtime_error("field 'patterns." + name + "." + point + "' must be a feature point's [x, y, z]");
          for (int k = 0; k < 3; ++k) p(*f, k) = v[size_t(k)].get<double>();
        }
        c.patterns[s] = p;
      }
    return c;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(e.what());
  }
}

std::filesystem::path arkitCalibrationPathFor(const std::filesystem::path& rigPath) {
  std::string name = rigPath.filename().string();
  for (const char* ext : {".rig.json", ".json"})
    if (name.size() > std::strlen(ext) && name.compare(name.size() - std::strlen(ext), std::string::npos, ext) == 0) {
      name.resize(name.size() - std::strlen(ext));
      break;
    }
  return rigPath.parent_path() / (name + ".rig.arkit.json");
}

void writeArkitCalibration(const ArkitCalibration& c, const std::filesystem::path& path) {
  writeFileAtomically(path, arkitCalibrationToJson(c).dump(1) + "\n");
}

ArkitCalibration readArkitCalibration(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return arkitCalibrationFromJson(nlohmann::json::parse(ss.str()));
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

}  // namespace fc
