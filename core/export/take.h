#pragma once
// A recorded take as the exporters read it: per frame the time, tracking status, head pose,
// the avatar's rigid transform and the rig's centre displacements (what drives the avatar),
// plus δv in IODs (what drives any other rig). Two files carry one: the studio's take
// (docs/cloning.md "Takes", format "facecloner-take") and `facecloner clone`'s anim.json
// (docs/cloning.md, frames with "displacements" and "avatar_transform"). Both are read here,
// GUI-free, so the CLI and the studio export the same numbers.
#include "core/clone/known_expressions.h"
#include "core/pose/head_pose.h"
#include "core/rig/rbf_deformer.h"

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <filesystem>
#include <string>
#include <vector>

namespace fc {

struct TakeFrame {
  double timeSec = 0;
  std::string status;                    // tracked | lost | recovered
  HeadPose pose;                         // head → camera
  Eigen::Affine3d avatarTransform = Eigen::Affine3d::Identity();  // rigid pose of the avatar, mesh frame
  FeatureDisplacementsF displacements;   // K×3, mesh units, the rig's centres
  FeatureTable dv = zeroFeatureTable();  // per extended feature, head frame, IODs
};

struct Take {
  std::string meshHash;  // the rig's mesh the displacements belong to ("" if the file did not say)
  int featureCount = 0;  // K
  std::vector<TakeFrame> frames;
  bool empty() const { return frames.empty(); }
};

// The studio's take document (format "facecloner-take", version 1); floats at the digits
// that read back to the same float.
nlohmann::json takeToJson(const Take& take);
// The same document as text, one line per frame (what the studio saves).
std::string takeToText(const Take& take);
// Either layout (a take, or an anim.json written with displacements). Throws
// std::runtime_error naming the field, also for a non-finite number or a zero quaternion;
// a quaternion of another length is normalised.
Take takeFromJson(const nlohmann::json& j);
// Reads a file of either layout; errors carry the file name.
Take readTakeFile(const std::filesystem::path& path);

// Throws std::runtime_error unless the take was recorded on this rig's mesh (hash, when the
// take names one) with K centres, and every frame carries K displacements.
void checkTakeMatchesRig(const Take& take, const std::string& rigMeshHash, int rigFeatureCount);

}  // namespace fc
