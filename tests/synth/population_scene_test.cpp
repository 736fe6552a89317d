// populationScene: the room of each face in `facecloner evaluate-pose`, shared with the tests
// that replay one of its runs (a change here changes every population figure in the docs).
#include "core/synth/population_scene.h"

#include <gtest/gtest.h>

#include <set>

namespace fc {
namespace {

TEST(PopulationScene, TheLightVariesWithTheFaceAndTheLightingMotionKeepsItsOwnAzimuth) {
  const PinholeCamera camera = PinholeCamera::forImage(1280, 720, 1000);
  std::set<std::pair<double, double>> rooms;
  for (std::size_t face = 0; face < 15; ++face) {
    const PopulationScene p = populationScene(MotionScript::builtin("yaw"), face, 0, camera);
    EXPECT_EQ(p.scene.camera.fx, camera.fx);
    EXPECT_EQ(p.seed, 1 + 7 * face);
    for (const MotionKey& k : p.script.keys()) EXPECT_EQ(k.lightAzimuth, p.script.keys().front().lightAzimuth);
    rooms.insert({p.scene.lightElevationDeg, p.script.keys().front().lightAzimuth});
  }
  EXPECT_EQ(rooms.size(), 15u) << "3 elevations × 5 azimuths: every one of 15 faces in its own room";

  const MotionScript lighting = MotionScript::builtin("lighting");
  const PopulationScene p = populationScene(lighting, 3, 2, camera);
  EXPECT_EQ(p.seed, 1u + 7 * 3 + 2);
  ASSERT_EQ(p.script.keys().size(), lighting.keys().size());
  for (std::size_t i = 0; i < lighting.keys().size(); ++i)
    EXPECT_EQ(p.script.keys()[i].lightAzimuth, lighting.keys()[i].lightAzimuth);
}

}  // namespace
}  // namespace fc
