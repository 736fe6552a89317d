#include "core/synth/scripted_scene.h"

#include "core/synth/cluttered_background.h"

namespace fc {

ScriptedScene::ScriptedScene(SyntheticRenderer& renderer, MotionScript script, SceneOptions base, std::uint64_t seed)
    : renderer_(renderer), script_(std::move(script)), base_(std::move(base)) {
  base_.background = clutteredBackground({base_.camera.width, base_.camera.height}, seed);
  start_ = renderer_.head().frontalPose(base_.camera);
}

SynthFrame ScriptedScene::frame(int index, const Positions* deformed) const {
  SynthFrame f;
  f.index = index;
  f.channels = script_.at(index);
  f.pose = script_.pose(index, start_);
  SceneOptions scene = base_;
  scene.lightGain = f.channels.light;
  scene.lightAzimuthDeg = f.channels.lightAzimuth;
  f.image = renderer_.render(deformed, f.pose, scene);
  if (!features_.empty()) {
    const ImagePoints all = renderer_.projectVertices(deformed, f.pose, scene.camera);
    f.features.resize(static_cast<Eigen::Index>(features_.size()), 2);
    const std::vector<bool> visible = renderer_.visibleVertices(deformed, f.pose, scene);
    for (size_t i = 0; i < features_.size(); ++i) {
      f.features.row(Eigen::Index(i)) = all.row(features_[i].vertex);
      f.featureVisible.push_back(visible[size_t(features_[i].vertex)]);
    }
  }
  if (f.channels.occluder > 0) {
    const cv::Mat face = renderer_.head().silhouette(deformed, f.pose, scene.camera);
    // Hand size in pixels at the head's depth, so it scales with the face.
    const double z = f.pose.translation.z();
    // A hand that hides most of the face is held nearer the camera than the head, so it looks
    // larger: above 45 % it is drawn at twice the head-depth size (one hand cannot cover 70 %
    // of a face at the face's own depth).
    const double near = f.channels.occluder > 0.45 ? 2.0 : 1.0;
    const cv::Size2d hand(near * scene.camera.fx * kHandWidthMm / z, near * scene.camera.fy * kHandHeightMm / z);
    f.occluder = placeOccluder(face, hand, f.channels.occluder);
    f.occludedFraction = occludedFraction(face, f.occluder);
    drawOccluder(f.image, f.occluder);
  }
  return f;
}

}  // namespace fc
