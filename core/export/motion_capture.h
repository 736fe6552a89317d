#pragma once
// The head's motion as BVH: one ROOT joint "Head" at the avatar's rest centre with six
// channels (position, then rotations Z X Y: R = Rz·Rx·Ry, the order most BVH tools read), one
// frame per take frame at the take's mean frame interval. The frame is the mesh frame (+Y up,
// face toward +Z, mesh units), which is BVH's usual Y-up convention. The joint's position is
// where the avatar's rigid transform takes the rest centre; its rotation is the transform's
// rotation, so applying the joint to the rest avatar reproduces the take's posed head.
#include "core/export/take.h"

#include <Eigen/Core>

#include <filesystem>
#include <string>

namespace fc {

std::string takeBvh(const Take& take, const Eigen::Vector3d& restCentre, double boneLength);
// Atomic.
void writeTakeBvh(const Take& take, const Eigen::Vector3d& restCentre, double boneLength,
                  const std::filesystem::path& path);
// Mean frame interval of a take (1/30 s for a single frame).
double meanFrameInterval(const Take& take);

}  // namespace fc
