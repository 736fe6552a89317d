#pragma once
// Scripted 6-DoF head motion (plus lighting and occluder) for the ground-truth harness.
//
// A script is a list of key frames; between two keys every channel follows a smoothstep
// ease (zero velocity at the keys), so a key's values are hit exactly at its frame — which is
// what lets a test check that "yaw reaches ±45°". Rotations are the HeadPose Euler angles
// (core/pose: R = Ry(yaw)·Rx(pitch)·Rz(roll), degrees); translations are millimetre offsets
// in the camera frame from the start position (the head's frontal pose at the default
// distance, see SyntheticHead::frontalPose).
//
// Text format (docs/synthetic.md has the full description and an example):
//   # comment                        anything after '#' is ignored
//   frames 120                       total frame count (optional: default last key + 1)
//   columns frame yaw pitch roll     the columns of the key rows that follow, any order;
//                                    known: frame yaw pitch roll tx ty tz light light_azimuth occluder
//   0    0   0  0                    one key per row (frame numbers increasing)
//   30  45   0  0
// Channels not listed keep their defaults (0, light = 1, light_azimuth = kDefaultLightAzimuthDeg).

#include "core/pose/head_pose.h"

#include <filesystem>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace fc {

// Where the key light comes from when a script does not say (also SceneOptions' default).
constexpr double kDefaultLightAzimuthDeg = -25.0;

class MotionScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The scripted channels at one key (or, interpolated, at one frame).
struct MotionKey {
  double frame = 0;
  double yaw = 0, pitch = 0, roll = 0;   // degrees
  double tx = 0, ty = 0, tz = 0;         // mm, offset from the start position, camera frame
  double light = 1.0;                    // key-light gain
  double lightAzimuth = kDefaultLightAzimuthDeg;  // degrees, − = light from the camera's left
  double occluder = 0;                   // fraction of the face's pixels hidden by the occluder (0..1)
};

class MotionScript {
 public:
  MotionScript() = default;
  MotionScript(std::string name, std::vector<MotionKey> keys, int frameCount = 0);

  const std::string& name() const { return name_; }
  int frameCount() const { return frameCount_; }
  const std::vector<MotionKey>& keys() const { return keys_; }

  // The channels at a frame (clamped to the first/last key outside their range).
  MotionKey at(int frame) const;
  // The head pose at a frame, given the start pose (frontal, at the default distance).
  HeadPose pose(int frame, const HeadPose& start) const;
  // The same motion stretched or squeezed onto frameCount frames (for --frames N); key
  // frames are rounded to whole frames. Throws if two keys would share a frame.
  MotionScript resampled(int frameCount) const;

  // The built-in cases: translation, yaw, pitch, roll, depth, combined, lighting, occluder, drift.
  static const std::vector<std::string>& builtinNames();
  static MotionScript builtin(const std::string& name);  // throws MotionScriptError if unknown
  static MotionScript parse(std::istream& in, const std::string& name = "script");
  static MotionScript load(const std::filesystem::path& file);
  // A built-in name, or else a file path.
  static MotionScript fromNameOrFile(const std::string& nameOrPath);

  void write(std::ostream& out) const;  // in the text format above (parse(write(s)) == s)

 private:
  std::string name_;
  std::vector<MotionKey> keys_;
  int frameCount_ = 0;
};

}  // namespace fc
