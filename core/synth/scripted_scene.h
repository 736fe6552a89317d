#pragma once
// One scripted ground-truth sequence: a renderer, a motion script and a seeded background,
// turned into frames that carry their own truth (pose, lighting, occluded fraction).

#include "core/synth/feature_vertices.h"
#include "core/synth/motion_script.h"
#include "core/synth/occluder.h"
#include "core/synth/synthetic_renderer.h"

#include <cstdint>

namespace fc {

struct SynthFrame {
  int index = 0;
  cv::Mat image;              // BGR CV_8UC3
  HeadPose pose;              // true head → camera pose (absolute)
  MotionKey channels;         // the script's values at this frame
  Occluder occluder;          // where the hand was drawn (visible = false if none)
  double occludedFraction = 0;  // measured share of the face's pixels under the hand
  ImagePoints features;       // true image positions of ScriptedScene::features(), same order
  std::vector<bool> featureVisible;  // not hidden by the head itself (the hand not considered)
};

class ScriptedScene {
 public:
  // base: camera and lighting defaults; its background is replaced by the seeded clutter.
  ScriptedScene(SyntheticRenderer& renderer, MotionScript script, SceneOptions base, std::uint64_t seed = 1);

  const MotionScript& script() const { return script_; }
  SyntheticRenderer& renderer() const { return renderer_; }
  const SceneOptions& baseScene() const { return base_; }
  HeadPose startPose() const { return start_; }
  int frameCount() const { return script_.frameCount(); }

  HeadPose truePose(int frame) const { return script_.pose(frame, start_); }

  // Feature points whose true image positions (and self-occlusion visibility, which costs a
  // second render per frame) each frame carries. Empty by default.
  void setFeatures(std::vector<FeatureVertex> features) { features_ = std::move(features); }
  const std::vector<FeatureVertex>& features() const { return features_; }
  // deformed: mesh-frame vertices for an expression, or null for the rest shape.
  SynthFrame frame(int index, const Positions* deformed = nullptr) const;

 private:
  SyntheticRenderer& renderer_;
  MotionScript script_;
  SceneOptions base_;
  HeadPose start_;
  std::vector<FeatureVertex> features_;
};

}  // namespace fc
