#include "core/clone/synthetic_frame_source.h"

namespace fc {

SyntheticFrameSource::SyntheticFrameSource(SyntheticRenderer& renderer, MotionScript script, SceneOptions base,
                                           ExpressionAt expression, std::uint64_t seed, double fps)
    : scene_(renderer, std::move(script), std::move(base), seed), expression_(std::move(expression)),
      fps_(fps > 0 ? fps : 30) {}

std::optional<SourceFrame> SyntheticFrameSource::next() {
  if (next_ >= scene_.frameCount()) return std::nullopt;
  std::optional<Positions> deformed;
  if (expression_) deformed = expression_(next_);
  const SynthFrame sf = scene_.frame(next_, deformed ? &*deformed : nullptr);
  SourceFrame f;
  f.index = next_++;
  f.image = sf.image;
  f.timeSec = f.index / fps_;
  f.truePose = sf.pose;
  return f;
}

std::string SyntheticFrameSource::describe() const {
  return "synthetic '" + scene_.script().name() + "', " + std::to_string(scene_.frameCount()) + " frames";
}

}  // namespace fc
