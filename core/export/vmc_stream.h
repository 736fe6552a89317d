#pragma once
// Live streaming to VMC-protocol receivers ("Marionette": VSeeFace, Warudo, VNyan, EVMC4U)
// over OSC/UDP with liblo (Debian liblo-dev). Per frame:
//   /VMC/Ext/Bone/Pos  "Head" px py pz qx qy qz qw   the head's rotation relative to neutral
//   /VMC/Ext/Blend/Val name value                    for each shape (ARKit names or VRM presets)
//   /VMC/Ext/Blend/Apply
//   /VMC/Ext/OK 1, /VMC/Ext/T time
// as one OSC bundle (or, for receivers that cannot take bundles, as separate messages).
// Coordinates are Unity's, as the protocol defines them: left-handed, +Y up, the avatar
// looking along +Z with its right at +X. The mesh frame (+Y up, face toward +Z, the subject's
// left at +X, right-handed) maps to it by the reflection S = diag(−1, 1, 1): a rotation R
// becomes S·R·S, i.e. quaternion (w, x, y, z) → (w, x, −y, −z). Bone positions are local to
// the parent (the neck), so the head's is 0: its motion is the rotation.
//
// Never blocks the caller: post() leaves the newest frame in a one-frame mailbox and returns;
// a sender thread sends it. A frame replaced before it was sent is counted as dropped, so a
// slow network costs frames of the stream, never frames of the pipeline; UDP to a receiver
// that is not running simply goes nowhere.
#include "core/clone/clone_pipeline.h"
#include "core/export/arkit_shapes.h"

#include <Eigen/Geometry>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace fc {

enum class VmcShapeNames { Arkit, VrmPresets };

struct VmcSettings {
  std::string host = "127.0.0.1";
  int port = 39539;
  bool bundle = true;
  VmcShapeNames names = VmcShapeNames::Arkit;
};

// "HOST:PORT", "HOST" (port 39539) or ":PORT"; throws std::invalid_argument with the reason.
VmcSettings parseVmcTarget(const std::string& target);

struct VmcFrame {
  double timeSec = 0;
  Eigen::Quaterniond headRotation = Eigen::Quaterniond::Identity();  // mesh frame, relative to neutral
  ArkitWeights weights{};
};

// What one cloned frame streams: its time, the avatar's head rotation, ARKit weights of its δv.
VmcFrame vmcFrameFrom(const ClonedFrame& f, const ArkitCalibration& calibration = {});

// The (name, value) pairs one frame sends: the 52 ARKit weights, or the VRM 0 presets made
// from them (A jawOpen, I stretch, U pucker, E smile·(1−jaw) half, O funnel, Blink_L/R,
// Joy smile, Angry browDown, Sorrow browInnerUp without smile, Fun 0).
std::vector<std::pair<std::string, float>> vmcBlendValues(const ArkitWeights& w, VmcShapeNames names);
// The head rotation in Unity's frame, (x, y, z, w) as the message carries it.
Eigen::Vector4f vmcHeadQuaternion(const Eigen::Quaterniond& meshFrameRotation);

struct VmcStats {
  long posted = 0, sent = 0, dropped = 0, errors = 0;
  std::string lastError;
};

class VmcSender {
 public:
  // Resolves the host (throws std::runtime_error "… does not resolve") and starts the thread.
  explicit VmcSender(VmcSettings settings);
  ~VmcSender();
  VmcSender(const VmcSender&) = delete;
  VmcSender& operator=(const VmcSender&) = delete;

  void post(const VmcFrame& frame);  // never blocks on the network
  VmcStats stats() const;
  const VmcSettings& settings() const { return settings_; }

 private:
  void run();
  void sendFrame(const VmcFrame& f);

  VmcSettings settings_;
  struct Address;
  std::unique_ptr<Address> address_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<VmcFrame> pending_;
  bool stop_ = false;
  VmcStats stats_;
  std::thread thread_;
};

}  // namespace fc
