#pragma once
// A recorded take: per frame the time, tracking status, head pose and the rig's centre
// displacements (what drives the avatar), plus δv in IODs (what drives any other rig).
// Saved as JSON (docs/cloning.md "Takes"), atomically; a take plays back identically
// because playback re-applies exactly these numbers.
#include "core/clone/clone_pipeline.h"

#include <QString>

#include <vector>

namespace fc::ui {

struct TakeFrame {
  double timeSec = 0;
  std::string status;            // tracked | lost | recovered
  HeadPose pose;
  Eigen::Affine3d avatarTransform = Eigen::Affine3d::Identity();
  FeatureDisplacementsF displacements;  // K×3, mesh units, the rig's centres
  FeatureTable dv = zeroFeatureTable(); // per extended feature, head frame, IODs
};

struct Take {
  std::string meshHash;          // the rig's mesh the displacements belong to
  int featureCount = 0;
  std::vector<TakeFrame> frames;
  bool empty() const { return frames.empty(); }
};

TakeFrame takeFrameFrom(const ClonedFrame& f);
// Throws std::runtime_error naming the problem (file, field).
void writeTake(const Take& take, const QString& path);
Take readTake(const QString& path);

}  // namespace fc::ui
