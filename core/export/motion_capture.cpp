#include "core/export/motion_capture.h"

#include "core/mesh/atomic_file.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace fc {
namespace {

constexpr double kDeg = 180.0 / M_PI;

// Angles (z, x, y) in degrees with R = Rz(z)·Rx(x)·Ry(y), x in [−90°, 90°]; near the previous
// frame's where two readings exist, so curves do not jump by 360°.
Eigen::Vector3d zxyAngles(const Eigen::Matrix3d& R, const Eigen::Vector3d& previous) {
  // R = Rz Rx Ry: R(2,1) = sin x; R(0,1) = −sin z cos x; R(1,1) = cos z cos x;
  // R(2,0) = −cos x sin y; R(2,2) = cos x cos y.
  const double x = std::asin(std::clamp(R(2, 1), -1.0, 1.0));
  double z, y;
  if (std::abs(R(2, 1)) < 1 - 1e-12) {
    z = std::atan2(-R(0, 1), R(1, 1));
    y = std::atan2(-R(2, 0), R(2, 2));
  } else {  // gimbal lock: put all of the remaining turn into z
    z = std::atan2(R(1, 0), R(0, 0));
    y = 0;
  }
  Eigen::Vector3d a(z * kDeg, x * kDeg, y * kDeg);
  for (int i : {0, 2})
    while (a[i] - previous[i] > 180) a[i] -= 360;
  for (int i : {0, 2})
    while (a[i] - previous[i] < -180) a[i] += 360;
  return a;
}

}  // namespace

double meanFrameInterval(const Take& take) {
  if (take.frames.size() < 2) return 1.0 / 30;
  const double span = take.frames.back().timeSec - take.frames.front().timeSec;
  return span > 0 ? span / double(take.frames.size() - 1) : 1.0 / 30;
}

std::string takeBvh(const Take& take, const Eigen::Vector3d& c, double boneLength) {
  if (take.frames.empty()) throw std::runtime_error("the take has no frames");
  std::string s;
  char line[256];
  std::snprintf(line, sizeof line,
                "HIERARCHY\nROOT Head\n{\n\tOFFSET %.9g %.9g %.9g\n"
                "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                "\tEnd Site\n\t{\n\t\tOFFSET 0 %.9g 0\n\t}\n}\n",
                c.x(), c.y(), c.z(), boneLength);
  s += line;
  std::snprintf(line, sizeof line, "MOTION\nFrames: %zu\nFrame Time: %.9g\n", take.frames.size(), meanFrameInterval(take));
  s += line;
  Eigen::Vector3d prev = Eigen::Vector3d::Zero();
  for (const TakeFrame& f : take.frames) {
    const Eigen::Vector3d p = f.avatarTransform * c;  // where the rigid motion takes the joint
    const Eigen::Vector3d a = zxyAngles(f.avatarTransform.rotation(), prev);
    prev = a;
    std::snprintf(line, sizeof line, "%.9g %.9g %.9g %.9g %.9g %.9g\n", p.x(), p.y(), p.z(), a[0], a[1], a[2]);
    s += line;
  }
  return s;
}

void writeTakeBvh(const Take& take, const Eigen::Vector3d& restCentre, double boneLength,
                  const std::filesystem::path& path) {
  writeFileAtomically(path, takeBvh(take, restCentre, boneLength));
}

}  // namespace fc
