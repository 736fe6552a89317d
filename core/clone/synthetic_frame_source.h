#pragma once
// Frames from the synthetic renderer (core/synth's interface; fc_render draws them): a scripted
// head motion over a seeded cluttered background, with an optional expression per frame (the
// deformed mesh-frame vertices), every frame carrying its true pose. For demos, tests and
// `facecloner bench`. The renderer is used from the thread that calls next(): VTK's GL
// context is not shared, so one source per renderer and one capture thread.

#include "core/clone/frame_source.h"
#include "core/synth/scripted_scene.h"

#include <functional>
#include <optional>

namespace fc {

// Mesh-frame vertices of the expression at a frame, or nothing for the rest shape.
using ExpressionAt = std::function<std::optional<Positions>(int frame)>;

class SyntheticFrameSource final : public FrameSource {
 public:
  SyntheticFrameSource(SyntheticRenderer& renderer, MotionScript script, SceneOptions base = {},
                       ExpressionAt expression = {}, std::uint64_t seed = 1, double fps = 30);
  std::optional<SourceFrame> next() override;
  bool live() const override { return false; }
  double fps() const override { return fps_; }
  int frameCount() const override { return scene_.frameCount(); }
  std::string describe() const override;
  const ScriptedScene& scene() const { return scene_; }

 private:
  ScriptedScene scene_;
  ExpressionAt expression_;
  double fps_;
  int next_ = 0;
};

}  // namespace fc
