#include "core/export/vmc_stream.h"

#include <lo/lo.h>

#include <netdb.h>
#include <sys/socket.h>

#include <algorithm>
#include <stdexcept>

namespace fc {
namespace {

float shape(const ArkitWeights& w, const char* name) { return w[size_t(arkitShapeIndex(name))]; }

}  // namespace

VmcSettings parseVmcTarget(const std::string& target) {
  VmcSettings s;
  const auto colon = target.rfind(':');
  std::string host = colon == std::string::npos ? target : target.substr(0, colon);
  if (colon != std::string::npos) {
    const std::string port = target.substr(colon + 1);
    if (port.empty() || port.find_first_not_of("0123456789") != std::string::npos || port.size() > 5)
      throw std::invalid_argument("VMC target '" + target + "': the port must be a number");
    s.port = std::stoi(port);
    if (s.port < 1 || s.port > 65535) throw std::invalid_argument("VMC target '" + target + "': port out of range");
  }
  if (!host.empty()) s.host = host;
  return s;
}

VmcFrame vmcFrameFrom(const ClonedFrame& f, const ArkitCalibration& calibration) {
  VmcFrame v;
  v.timeSec = f.timeSec;
  v.headRotation = Eigen::Quaterniond(f.avatarTransform.rotation());
  v.weights = arkitWeights(f.dv, calibration);
  return v;
}

std::vector<std::pair<std::string, float>> vmcBlendValues(const ArkitWeights& w, VmcShapeNames names) {
  std::vector<std::pair<std::string, float>> v;
  if (names == VmcShapeNames::Arkit) {
    for (int s = 0; s < kArkitShapeCount; ++s) v.emplace_back(arkitShapeNames()[size_t(s)], w[size_t(s)]);
    return v;
  }
  const float jaw = shape(w, "jawOpen");
  const float smile = 0.5f * (shape(w, "mouthSmileLeft") + shape(w, "mouthSmileRight"));
  const float stretch = 0.5f * (shape(w, "mouthStretchLeft") + shape(w, "mouthStretchRight"));
  const float down = 0.5f * (shape(w, "browDownLeft") + shape(w, "browDownRight"));
  v = {{"A", jaw},
       {"I", stretch},
       {"U", shape(w, "mouthPucker")},
       {"E", 0.5f * smile * (1 - jaw)},
       {"O", shape(w, "mouthFunnel")},
       {"Blink_L", shape(w, "eyeBlinkLeft")},
       {"Blink_R", shape(w, "eyeBlinkRight")},
       {"Joy", smile},
       {"Angry", down},
       {"Sorrow", std::max(0.0f, shape(w, "browInnerUp") - smile)},
       {"Fun", 0.0f}};
  return v;
}

Eigen::Vector4f vmcHeadQuaternion(const Eigen::Quaterniond& r) {
  const Eigen::Quaterniond q = r.normalized();
  return Eigen::Vector4f(float(q.x()), float(-q.y()), float(-q.z()), float(q.w()));
}

struct VmcSender::Address {
  lo_address a = nullptr;
  ~Address() {
    if (a) lo_address_free(a);
  }
};

VmcSender::VmcSender(VmcSettings settings) : settings_(std::move(settings)), address_(std::make_unique<Address>()) {
  if (settings_.port < 1 || settings_.port > 65535) throw std::runtime_error("VMC: port out of range");
  // Resolve now, so a host that does not resolve is an error the user sees at once, not a
  // silent stream to nowhere (liblo would resolve on each send).
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = ::getaddrinfo(settings_.host.c_str(), std::to_string(settings_.port).c_str(), &hints, &found);
  if (rc != 0 || !found)
    throw std::runtime_error("VMC receiver host '" + settings_.host + "' does not resolve (" + gai_strerror(rc) + ")");
  ::freeaddrinfo(found);
  address_->a = lo_address_new_with_proto(LO_UDP, settings_.host.c_str(), std::to_string(settings_.port).c_str());
  if (!address_->a) throw std::runtime_error("VMC: liblo could not make an address for " + settings_.host);
  thread_ = std::thread([this] { run(); });
}

VmcSender::~VmcSender() {
  {
    std::lock_guard<std::mutex> l(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void VmcSender::post(const VmcFrame& frame) {
  {
    std::lock_guard<std::mutex> l(mutex_);
    ++stats_.posted;
    if (pending_) ++stats_.dropped;  // the receiver side fell behind: the newest frame wins
    pending_ = frame;
  }
  wake_.notify_one();
}

VmcStats VmcSender::stats() const {
  std::lock_guard<std::mutex> l(mutex_);
  return stats_;
}

void VmcSender::run() {
  for (;;) {
    VmcFrame f;
    {
      std::unique_lock<std::mutex> l(mutex_);
      wake_.wait(l, [&] { return stop_ || pending_.has_value(); });
      if (stop_) return;
      f = *pending_;
      pending_.reset();
    }
    sendFrame(f);
  }
}

void VmcSender::sendFrame(const VmcFrame& f) {
  // Messages in the order the protocol's receivers apply them: bone, shapes, then Apply.
  std::vector<std::pair<std::string, lo_message>> msgs;
  auto add = [&](const char* path, lo_message m) { msgs.emplace_back(path, m); };
  {
    lo_message m = lo_message_new();
    lo_message_add_int32(m, 1);
    add("/VMC/Ext/OK", m);
    m = lo_message_new();
    lo_message_add_float(m, float(f.timeSec));
    add("/VMC/Ext/T", m);
    const Eigen::Vector4f q = vmcHeadQuaternion(f.headRotation);
    m = lo_message_new();
    lo_message_add_string(m, "Head");
    for (float v : {0.0f, 0.0f, 0.0f, q[0], q[1], q[2], q[3]}) lo_message_add_float(m, v);
    add("/VMC/Ext/Bone/Pos", m);
  }
  for (const auto& [name, value] : vmcBlendValues(f.weights, settings_.names)) {
    lo_message m = lo_message_new();
    lo_message_add_string(m, name.c_str());
    lo_message_add_float(m, value);
    add("/VMC/Ext/Blend/Val", m);
  }
  add("/VMC/Ext/Blend/Apply", lo_message_new());

  int failures = 0;
  std::string error;
  if (settings_.bundle) {
    lo_bundle b = lo_bundle_new(LO_TT_IMMEDIATE);
    for (auto& [path, m] : msgs) lo_bundle_add_message(b, path.c_str(), m);
    if (lo_send_bundle(address_->a, b) < 0) {
      ++failures;
      error = lo_address_errstr(address_->a) ? lo_address_errstr(address_->a) : "send failed";
    }
    lo_bundle_free_recursive(b);  // frees the messages too
  } else {
    for (auto& [path, m] : msgs) {
      if (lo_send_message(address_->a, path.c_str(), m) < 0) {
        ++failures;
        error = lo_address_errstr(address_->a) ? lo_address_errstr(address_->a) : "send failed";
      }
      lo_message_free(m);
    }
  }
  std::lock_guard<std::mutex> l(mutex_);
  if (failures) {
    ++stats_.errors;
    stats_.lastError = error;
  } else {
    ++stats_.sent;
  }
}

}  // namespace fc
