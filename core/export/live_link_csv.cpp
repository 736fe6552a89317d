#include "core/export/live_link_csv.h"

#include "core/export/motion_capture.h"
#include "core/mesh/atomic_file.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace fc {
namespace {

std::string capitalised(const char* name) {
  std::string s = name;
  if (!s.empty()) s[0] = char(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

std::string timecode(double t, int fps) {
  const long frames = long(std::floor(t * fps + 1e-9));
  const double sub = t * fps - double(frames);  // the sub-frame part, as Live Link Face writes it
  const long f = frames % fps, s = (frames / fps) % 60, m = (frames / fps / 60) % 60, h = frames / fps / 3600;
  char b[64];
  std::snprintf(b, sizeof b, "%02ld:%02ld:%02ld:%02ld.%03d", h, m, s, f, int(std::lround(sub * 1000)) % 1000);
  return b;
}

}  // namespace

std::string liveLinkCsvHeader() {
  std::string h = "Timecode,BlendShapeCount";
  for (const char* n : arkitShapeNames()) h += "," + capitalised(n);
  h += ",HeadYaw,HeadPitch,HeadRoll,LeftEyeYaw,LeftEyePitch,LeftEyeRoll,RightEyeYaw,RightEyePitch,RightEyeRoll";
  return h;
}

std::string takeLiveLinkCsv(const Take& take, const ArkitCalibration& calibration) {
  if (take.frames.empty()) throw std::runtime_error("the take has no frames");
  const int fps = std::max(1, int(std::lround(1.0 / meanFrameInterval(take))));
  std::string out = liveLinkCsvHeader() + "\n";
  const double t0 = take.frames.front().timeSec;
  const Eigen::Quaterniond q0 = take.frames.front().pose.rotation;
  char b[32];
  for (const TakeFrame& f : take.frames) {
    out += timecode(f.timeSec - t0, fps) + "," + std::to_string(kArkitShapeCount + 9);
    for (float w : arkitWeights(f.dv, calibration)) {
      std::snprintf(b, sizeof b, ",%.6g", double(w));
      out += b;
    }
    const EulerDeg e = HeadPose{f.pose.rotation * q0.conjugate(), Eigen::Vector3d::Zero()}.euler();
    for (double a : {e.yaw, e.pitch, e.roll}) {
      std::snprintf(b, sizeof b, ",%.6g", a * M_PI / 180.0);
      out += b;
    }
    out += ",0,0,0,0,0,0\n";
  }
  return out;
}

void writeTakeLiveLinkCsv(const Take& take, const ArkitCalibration& calibration, const std::filesystem::path& path) {
  writeFileAtomically(path, takeLiveLinkCsv(take, calibration));
}

}  // namespace fc
