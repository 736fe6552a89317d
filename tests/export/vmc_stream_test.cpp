// VMC streaming (core/export/vmc_stream.h) received by real OSC receivers on loopback: a liblo
// server (the library VMC tools are built on) and liblo's own `oscdump` (liblo-tools; skipped
// with a message when it is missing). Checks the protocol's messages, their order, Unity's
// frame for the head, and that a receiver that is not there costs the sender nothing but
// dropped packets.
#include "core/export/vmc_stream.h"

#include <gtest/gtest.h>

#include <cstring>
#include <lo/lo.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <signal.h>
#include <sys/wait.h>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace fc {
namespace {

struct Received {
  std::mutex m;
  std::vector<std::string> paths;           // in arrival order
  std::vector<std::vector<float>> headPose;  // px py pz qx qy qz qw per Bone/Pos
  std::map<std::string, float> blends;       // the last value per name
};

// liblo hands out pointers into the OSC packet, 4-byte aligned, while lo_arg (a union with
// 64-bit members) asks for 8: read the arguments by address, never through lo_arg's members
// (UBSan: misaligned member access).
const char* stringArg(lo_arg* a) { return reinterpret_cast<const char*>(a); }
float floatArg(lo_arg* a) {
  float f;
  std::memcpy(&f, a, sizeof f);
  return f;
}

int onMessage(const char* path, const char* types, lo_arg** argv, int argc, lo_message, void* user) {
  auto* r = static_cast<Received*>(user);
  std::lock_guard<std::mutex> l(r->m);
  r->paths.push_back(path);
  const std::string p = path;
  if (p == "/VMC/Ext/Bone/Pos" && argc == 8 && types[0] == 's' && std::string(stringArg(argv[0])) == "Head") {
    std::vector<float> v;
    for (int i = 1; i < 8; ++i) v.push_back(floatArg(argv[i]));
    r->headPose.push_back(v);
  }
  if (p == "/VMC/Ext/Blend/Val" && argc == 2 && types[0] == 's' && types[1] == 'f') r->blends[stringArg(argv[0])] = floatArg(argv[1]);
  return 0;
}

VmcFrame turnedFrame(double yawDeg, float jaw) {
  VmcFrame f;
  f.timeSec = 1.5;
  // Mesh frame: +y up; a positive turn about +y takes the face (+z) toward +x, the subject's left.
  f.headRotation = Eigen::AngleAxisd(yawDeg * M_PI / 180, Eigen::Vector3d::UnitY());
  f.weights[size_t(arkitShapeIndex("jawOpen"))] = jaw;
  return f;
}

void waitFor(const std::function<bool()>& done) {
  for (int i = 0; i < 400 && !done(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

TEST(VmcStream, LibloServerReceivesBonesBlendsAndApplyInProtocolOrder) {
  for (bool bundle : {true, false}) {
    Received r;
    lo_server_thread st = lo_server_thread_new_with_proto(nullptr, LO_UDP, nullptr);  // a free port
    ASSERT_NE(st, nullptr);
    lo_server_thread_add_method(st, nullptr, nullptr, onMessage, &r);
    lo_server_thread_start(st);
    VmcSettings s;
    s.port = lo_server_thread_get_port(st);
    s.bundle = bundle;
    {
      VmcSender sender(s);
      sender.post(turnedFrame(20, 0.6f));
      waitFor([&] {
        std::lock_guard<std::mutex> l(r.m);
        return !r.paths.empty() && r.paths.back() == "/VMC/Ext/Blend/Apply";
      });
      waitFor([&] { return sender.stats().sent == 1; });  // counted after the last packet left
      EXPECT_EQ(sender.stats().sent, 1);
    }
    lo_server_thread_stop(st);
    lo_server_thread_free(st);
    ASSERT_FALSE(r.paths.empty());
    // Bone before the shapes, Apply last (a receiver applies what came before it).
    EXPECT_EQ(r.paths.back(), "/VMC/Ext/Blend/Apply") << "bundle " << bundle;
    const auto bone = std::find(r.paths.begin(), r.paths.end(), "/VMC/Ext/Bone/Pos");
    const auto firstBlend = std::find(r.paths.begin(), r.paths.end(), "/VMC/Ext/Blend/Val");
    ASSERT_NE(bone, r.paths.end());
    EXPECT_LT(bone, firstBlend);
    EXPECT_EQ(std::count(r.paths.begin(), r.paths.end(), "/VMC/Ext/Blend/Val"), kArkitShapeCount);
    EXPECT_EQ(r.blends.size(), size_t(kArkitShapeCount));
    EXPECT_FLOAT_EQ(r.blends["jawOpen"], 0.6f);
    EXPECT_FLOAT_EQ(r.blends["mouthSmileLeft"], 0.0f);
    // Unity (left-handed, avatar looking along +Z, its right at +X): turning to the subject's
    // left is a negative turn about +Y, so the quaternion's y is −sin(10°).
    ASSERT_EQ(r.headPose.size(), 1u);
    const auto& h = r.headPose[0];
    EXPECT_FLOAT_EQ(h[0], 0.0f);
    EXPECT_NEAR(h[4], -std::sin(10 * M_PI / 180), 1e-6);
    EXPECT_NEAR(h[6], std::cos(10 * M_PI / 180), 1e-6);
    EXPECT_NEAR(h[3], 0, 1e-7);
    EXPECT_NEAR(h[5], 0, 1e-7);
  }
}

TEST(VmcStream, VrmPresetsComeFromTheArkitWeights) {
  ArkitWeights w{};
  w[size_t(arkitShapeIndex("jawOpen"))] = 0.8f;
  w[size_t(arkitShapeIndex("eyeBlinkLeft"))] = 1.0f;
  w[size_t(arkitShapeIndex("mouthSmileLeft"))] = 0.4f;
  w[size_t(arkitShapeIndex("mouthSmileRight"))] = 0.6f;
  std::map<std::string, float> v;
  for (const auto& [n, x] : vmcBlendValues(w, VmcShapeNames::VrmPresets)) v[n] = x;
  for (const char* n : {"Joy", "Angry", "Sorrow", "Fun", "A", "I", "U", "E", "O", "Blink_L", "Blink_R"})
    EXPECT_TRUE(v.count(n)) << n;
  EXPECT_FLOAT_EQ(v["A"], 0.8f);
  EXPECT_FLOAT_EQ(v["Blink_L"], 1.0f);
  EXPECT_FLOAT_EQ(v["Blink_R"], 0.0f);
  EXPECT_FLOAT_EQ(v["Joy"], 0.5f);
}

TEST(VmcStream, AbsentReceiverDropsPacketsNeverBlocksAndBadTargetsAreClearErrors) {
  // A port nobody listens on: UDP goes nowhere (loopback may answer "connection refused").
  VmcSettings s;
  s.port = 9;  // discard: never a VMC receiver
  {
    VmcSender sender(s);
    for (int i = 0; i < 2000; ++i) sender.post(turnedFrame(i % 40 - 20, 0.1f));
    const VmcStats st = sender.stats();
    EXPECT_EQ(st.posted, 2000);
    // Every post returned at once: the frames the thread did not get to were replaced.
    EXPECT_GE(st.dropped + st.sent + st.errors, 1);
  }
  EXPECT_THROW(VmcSender(parseVmcTarget("no-such-host.invalid:39539")), std::runtime_error);
  EXPECT_THROW(parseVmcTarget("localhost:99999"), std::invalid_argument);
  EXPECT_THROW(parseVmcTarget("localhost:port"), std::invalid_argument);
  const VmcSettings d = parseVmcTarget("10.0.0.7");
  EXPECT_EQ(d.host, "10.0.0.7");
  EXPECT_EQ(d.port, 39539);
  EXPECT_EQ(parseVmcTarget(":40000").host, "127.0.0.1");
}

TEST(VmcStream, OscdumpReceivesOneBundlePerFrame) {
  if (std::system("command -v oscdump >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "oscdump (liblo-tools) is not installed (scripts/setup.sh --test-clients installs it)";
  // A free port: bind one with liblo, release it, hand it to oscdump.
  lo_server probe = lo_server_new_with_proto(nullptr, LO_UDP, nullptr);
  ASSERT_NE(probe, nullptr);
  const int port = lo_server_get_port(probe);
  lo_server_free(probe);
  const std::string log = "/tmp/fc_oscdump_" + std::to_string(::getpid()) + ".txt";
  const pid_t child = ::fork();
  if (child == 0) {
    std::freopen(log.c_str(), "w", stdout);
    ::execlp("oscdump", "oscdump", "-L", std::to_string(port).c_str(), static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  ASSERT_GT(child, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // oscdump binds its port
  VmcSettings s;
  s.port = port;
  constexpr int kFrames = 20;
  VmcStats st;
  {
    VmcSender sender(s);
    for (int i = 0; i < kFrames; ++i) {
      sender.post(turnedFrame(i, 0.05f * float(i)));
      std::this_thread::sleep_for(std::chrono::milliseconds(33));  // a 30 fps pipeline
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    st = sender.stats();
  }
  // At 30 fps the sender keeps up (a frame is dropped only if the thread was not scheduled
  // for 33 ms: allowed on a loaded machine, and then counted).
  EXPECT_EQ(st.sent + st.dropped, kFrames);
  EXPECT_GE(st.sent, kFrames - 2);
  ::kill(child, SIGTERM);
  ::waitpid(child, nullptr, 0);
  std::ifstream in(log);
  std::string line;
  int applies = 0, heads = 0, blends = 0;
  while (std::getline(in, line)) {
    applies += line.find("/VMC/Ext/Blend/Apply") != std::string::npos;
    heads += line.find("/VMC/Ext/Bone/Pos sfffffff \"Head\"") != std::string::npos;
    blends += line.find("/VMC/Ext/Blend/Val sf \"") != std::string::npos;
  }
  std::remove(log.c_str());
  EXPECT_EQ(applies, st.sent);  // every frame sent arrived whole
  EXPECT_EQ(heads, st.sent);
  EXPECT_EQ(blends, st.sent * kArkitShapeCount);
}

}  // namespace
}  // namespace fc
