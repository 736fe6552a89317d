#include "core/synth/population_scene.h"

#include <vector>

namespace fc {

PopulationScene populationScene(const MotionScript& script, std::size_t faceIndex, std::size_t motionIndex,
                                const PinholeCamera& camera) {
  static const double kAzimuths[] = {-50, -25, 0, 25, 50};
  static const double kElevations[] = {35, 15, 25};
  PopulationScene p{SceneOptions{}, script, 1 + 7 * std::uint64_t(faceIndex) + std::uint64_t(motionIndex)};
  p.scene.camera = camera;
  p.scene.lightElevationDeg = kElevations[faceIndex % 3];
  if (script.name() != "lighting") {
    // The lighting motion scripts its own azimuth; every other motion keeps this face's.
    std::vector<MotionKey> keys = script.keys();
    for (MotionKey& k : keys) k.lightAzimuth = kAzimuths[faceIndex % 5];
    p.script = MotionScript(script.name(), keys, script.frameCount());
  }
  return p;
}

}  // namespace fc
