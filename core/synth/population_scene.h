#pragma once
// The room each face of the population is rendered in by `facecloner evaluate-pose` (and the
// tests that replay one of its runs): the key light's elevation and azimuth vary with the
// face's place in its split, and the noise seed with the face and the motion's place in the
// run's list, so no face sees only one room and a run can be reproduced face by face.

#include "core/synth/motion_script.h"
#include "core/synth/synthetic_renderer.h"

#include <cstdint>

namespace fc {

struct PopulationScene {
  SceneOptions scene;   // camera as given, the light's elevation set
  MotionScript script;  // the motion, its light azimuth set (except for the lighting motion)
  std::uint64_t seed = 1;
};

// faceIndex: the face's index in its split (population.csv order); motionIndex: the motion's
// index in the run's --motions list. The "lighting" motion keeps its own scripted azimuth.
PopulationScene populationScene(const MotionScript& script, std::size_t faceIndex, std::size_t motionIndex,
                                const PinholeCamera& camera);

}  // namespace fc
