#include "core/synth/motion_script.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace fc {
namespace {

// One table of the channels, so parse, write and interpolation cannot disagree on them.
struct Channel {
  const char* name;
  double MotionKey::*field;
};
const std::array<Channel, 10>& channels() {
  static const std::array<Channel, 10> c{{{"frame", &MotionKey::frame},
                                          {"yaw", &MotionKey::yaw},
                                          {"pitch", &MotionKey::pitch},
                                          {"roll", &MotionKey::roll},
                                          {"tx", &MotionKey::tx},
                                          {"ty", &MotionKey::ty},
                                          {"tz", &MotionKey::tz},
                                          {"light", &MotionKey::light},
                                          {"light_azimuth", &MotionKey::lightAzimuth},
                                          {"occluder", &MotionKey::occluder}}};
  return c;
}

// Shorthand for the built-in tables below.
MotionKey key(double frame, double yaw, double pitch, double roll, double tx = 0, double ty = 0, double tz = 0) {
  MotionKey k;
  k.frame = frame;
  k.yaw = yaw;
  k.pitch = pitch;
  k.roll = roll;
  k.tx = tx;
  k.ty = ty;
  k.tz = tz;
  return k;
}
MotionKey withLight(MotionKey k, double gain, double azimuth) {
  k.light = gain;
  k.lightAzimuth = azimuth;
  return k;
}
MotionKey withOccluder(MotionKey k, double fraction) {
  k.occluder = fraction;
  return k;
}

}  // namespace

MotionScript::MotionScript(std::string name, std::vector<MotionKey> keys, int frameCount)
    : name_(std::move(name)), keys_(std::move(keys)) {
  if (keys_.empty()) throw MotionScriptError("motion script '" + name_ + "' has no key frames");
  for (size_t i = 0; i < keys_.size(); ++i) {
    if (!(keys_[i].frame >= 0)) throw MotionScriptError("motion script '" + name_ + "': negative key frame");
    if (i > 0 && !(keys_[i].frame > keys_[i - 1].frame))
      throw MotionScriptError("motion script '" + name_ + "': key frames must increase");
  }
  const int needed = static_cast<int>(std::floor(keys_.back().frame)) + 1;
  frameCount_ = frameCount > 0 ? frameCount : needed;
  if (frameCount_ < needed)
    throw MotionScriptError("motion script '" + name_ + "': frames " + std::to_string(frameCount_) +
                            " is shorter than its last key (" + std::to_string(needed - 1) + ")");
}

MotionKey MotionScript::at(int frame) const {
  const double f = frame;
  if (f <= keys_.front().frame) return keys_.front();
  if (f >= keys_.back().frame) return keys_.back();
  const auto hi = std::upper_bound(keys_.begin(), keys_.end(), f,
                                   [](double v, const MotionKey& k) { return v < k.frame; });
  const MotionKey& b = *hi;
  const MotionKey& a = *(hi - 1);
  // Smoothstep: zero velocity at each key (a head eases into its extreme and out again),
  // and the key's value exactly at the key's frame.
  const double u = (f - a.frame) / (b.frame - a.frame);
  const double s = u * u * (3.0 - 2.0 * u);
  MotionKey out;
  for (const Channel& c : channels()) out.*(c.field) = a.*(c.field) + s * (b.*(c.field) - a.*(c.field));
  out.frame = f;
  return out;
}

HeadPose MotionScript::pose(int frame, const HeadPose& start) const {
  const MotionKey k = at(frame);
  // The script's rotation is applied in the camera frame about the head centre, on top of
  // the start orientation (frontal, R = I, for every built-in script).
  HeadPose p = HeadPose::fromEuler({k.yaw, k.pitch, k.roll});
  p.rotation = (p.rotation * start.rotation).normalized();
  p.translation = start.translation + Eigen::Vector3d(k.tx, k.ty, k.tz);
  return p;
}

MotionScript MotionScript::resampled(int frameCount) const {
  if (frameCount < 2) throw MotionScriptError("a motion needs at least 2 frames");
  std::vector<MotionKey> keys = keys_;
  const double scale = frameCount_ > 1 ? double(frameCount - 1) / double(frameCount_ - 1) : 1.0;
  // Keys land on whole frames, so a stretched script still hits its extremes exactly.
  for (MotionKey& k : keys) k.frame = std::round(k.frame * scale);
  for (size_t i = 1; i < keys.size(); ++i)
    if (keys[i].frame <= keys[i - 1].frame)
      throw MotionScriptError("motion '" + name_ + "' has too many keys for " + std::to_string(frameCount) + " frames");
  return MotionScript(name_, keys, frameCount);
}

const std::vector<std::string>& MotionScript::builtinNames() {
  static const std::vector<std::string> names{"translation", "yaw",      "pitch",    "roll", "depth",
                                              "combined",    "lighting", "occluder", "drift",
                                              "yaw60",       "shake_fast", "occluder70"};
  return names;
}

MotionScript MotionScript::builtin(const std::string& name) {
  // Extremes are the issue's: yaw ±45°, pitch and roll ±30°; translations are in mm from
  // the start (≈ 460 mm from a 640-wide camera), chosen to keep the face inside 640×480.
  if (name == "translation")
    return {name,
            {key(0, 0, 0, 0), key(20, 0, 0, 0, 80), key(40, 0, 0, 0, -80), key(60, 0, 0, 0, 0, 0),
             key(80, 0, 0, 0, 0, 60), key(100, 0, 0, 0, 0, -60), key(119, 0, 0, 0)},
            120};
  if (name == "yaw") return {name, {key(0, 0, 0, 0), key(30, 45, 0, 0), key(90, -45, 0, 0), key(119, 0, 0, 0)}, 120};
  if (name == "pitch") return {name, {key(0, 0, 0, 0), key(30, 0, 30, 0), key(90, 0, -30, 0), key(119, 0, 0, 0)}, 120};
  if (name == "roll") return {name, {key(0, 0, 0, 0), key(30, 0, 0, 30), key(90, 0, 0, -30), key(119, 0, 0, 0)}, 120};
  if (name == "depth")  // back-and-forth: away from the camera, then toward it
    return {name, {key(0, 0, 0, 0), key(40, 0, 0, 0, 0, 0, 350), key(90, 0, 0, 0, 0, 0, -150), key(119, 0, 0, 0)}, 120};
  if (name == "combined")
    return {name,
            {key(0, 0, 0, 0), key(45, 30, 15, -10, 40, -20, 80), key(90, -35, -20, 15, -50, 30, -60),
             key(135, 20, -10, -20, 20, 20, 120), key(179, 0, 0, 0)},
            180};
  if (name == "lighting")  // the key light dims and swings across while the head turns a little
    return {name,
            {withLight(key(0, 0, 0, 0), 1.0, -60), withLight(key(40, 10, 0, 0), 0.35, 10),
             withLight(key(80, -10, 0, 0), 1.2, 60), withLight(key(119, 0, 0, 0), 1.0, -60)},
            120};
  if (name == "occluder")  // a hand slides in to hide 30% of the face, holds, leaves
    return {name,
            {key(0, 0, 0, 0), key(20, 5, 0, 0), withOccluder(key(35, 8, 3, 0), 0.3), withOccluder(key(50, 5, 0, 0), 0.3),
             key(65, -3, 0, 0), key(89, 0, 0, 0)},
            90};
  if (name == "drift")  // 1000 frames of slow motion that ends exactly frontal, at the start
    return {name,
            {key(0, 0, 0, 0), key(200, 25, 10, 0, 30, 0, 0), key(400, -25, -10, 10, -30, 0, 60),
             key(600, 15, -15, -10, 0, 20, 0), key(800, -10, 10, 5, 0, 0, -40), key(999, 0, 0, 0)},
            1000};
  // Issue 16's harder cases.
  if (name == "yaw60") return {name, {key(0, 0, 0, 0), key(45, 60, 0, 0), key(135, -60, 0, 0), key(179, 0, 0, 0)}, 180};
  if (name == "shake_fast") {  // head shakes ±25° in 8 frames a swing: ≥ 150°/s on average at 30 fps
    std::vector<MotionKey> k{key(0, 0, 0, 0), key(10, 0, 0, 0)};
    for (int i = 0; i < 6; ++i) k.push_back(key(18 + 8 * i, i % 2 ? -25 : 25, 0, 0));
    k.push_back(key(70, 0, 0, 0));
    k.push_back(key(89, 0, 0, 0));
    return {name, k, 90};
  }
  if (name == "occluder70")  // a hand near the camera hides 75% of the face for a second (30 frames)
    return {name,
            {key(0, 0, 0, 0), key(15, 5, 0, 0), withOccluder(key(30, 5, 0, 0), 0.75), withOccluder(key(60, 5, 0, 0), 0.75),
             key(70, 0, 0, 0), key(99, 0, 0, 0)},
            100};
  throw MotionScriptError("unknown motion '" + name + "'");
}

MotionScript MotionScript::parse(std::istream& in, const std::string& name) {
  std::vector<const Channel*> columns;
  std::vector<MotionKey> keys;
  int frames = 0;
  std::string line;
  int lineNo = 0;
  auto fail = [&](const std::string& what) {
    throw MotionScriptError(name + ":" + std::to_string(lineNo) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++lineNo;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string first;
    if (!(words >> first)) continue;
    if (first == "frames") {
      if (!(words >> frames) || frames < 2) fail("'frames' needs a count of at least 2");
    } else if (first == "columns") {
      columns.clear();
      std::string col;
      while (words >> col) {
        const auto it = std::find_if(channels().begin(), channels().end(),
                                     [&](const Channel& c) { return col == c.name; });
        if (it == channels().end()) fail("unknown column '" + col + "'");
        columns.push_back(&*it);
      }
      if (columns.empty() || columns.front()->field != &MotionKey::frame) fail("the first column must be 'frame'");
    } else {
      if (columns.empty()) fail("a 'columns' line must come before the key rows");
      std::istringstream row(line);
      MotionKey k;
      for (const Channel* c : columns) {
        std::string tok;
        if (!(row >> tok)) fail("expected " + std::to_string(columns.size()) + " values");
        try {
          size_t used = 0;
          k.*(c->field) = std::stod(tok, &used);
          if (used != tok.size()) throw std::invalid_argument(tok);
        } catch (const std::exception&) {
          fail("'" + tok + "' is not a number");
        }
      }
      std::string extra;
      if (row >> extra) fail("too many values");
      keys.push_back(k);
    }
  }
  if (keys.empty()) throw MotionScriptError(name + ": no key rows");
  return MotionScript(name, keys, frames);
}

MotionScript MotionScript::load(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw MotionScriptError("cannot read motion file " + file.string());
  // Errors name the file as given; the script itself is named after the file's stem.
  const MotionScript s = parse(in, file.string());
  return MotionScript(file.stem().string(), s.keys(), s.frameCount());
}

MotionScript MotionScript::fromNameOrFile(const std::string& nameOrPath) {
  const auto& names = builtinNames();
  if (std::find(names.begin(), names.end(), nameOrPath) != names.end()) return builtin(nameOrPath);
  if (std::filesystem::exists(nameOrPath)) return load(nameOrPath);
  std::string known;
  for (const auto& n : names) known += " " + n;
  throw MotionScriptError("'" + nameOrPath + "' is neither a built-in motion (" + known.substr(1) + ") nor a file");
}

void MotionScript::write(std::ostream& out) const {
  out << "# facecloner motion script: " << name_ << "\nframes " << frameCount_ << "\ncolumns";
  for (const Channel& c : channels()) out << ' ' << c.name;
  out << '\n' << std::setprecision(12);
  for (const MotionKey& k : keys_) {
    for (size_t i = 0; i < channels().size(); ++i) out << (i ? " " : "") << k.*(channels()[i].field);
    out << '\n';
  }
}

}  // namespace fc
