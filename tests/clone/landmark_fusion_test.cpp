// The fusion rule of landmark_fusion.h on hand-made points: LK kept inside the dead zone,
// the network taken past full trust, a blend between, held points decided by the network,
// the network's neutral as the mean of the calibration frames, and the point mask.
#include "core/clone/landmark_fusion.h"

#include <gtest/gtest.h>

namespace fc {
namespace {

constexpr double kIodPx = 100;

TrackedPoint at(float x, float y, TrackedPoint::Source s = TrackedPoint::Source::Anchored) {
  TrackedPoint p;
  p.position = {x, y};
  p.confidence = s == TrackedPoint::Source::Held ? 0.2f : 1.f;
  p.source = s;
  return p;
}

LandmarkFusion fusionAtOrigin(LandmarkFusionOptions o) {
  o.networkGain = 1;
  LandmarkFusion f(o);
  f.reset({{0, 0}}, kIodPx);
  f.addNeutral({{10, 10}});  // the network's bias on this face: +10 px each way
  return f;
}

TEST(LandmarkFusion, LkInsideTheDeadZoneNetworkPastFullTrustBlendBetween) {
  LandmarkFusionOptions o;
  o.points.clear();
  o.deadZoneIod = 0.06;
  o.fullTrustIod = 0.16;
  const LandmarkFusion f = fusionAtOrigin(o);
  // Disagreement 4 px = 0.04 IOD: LK's 1 px stays.
  EXPECT_NEAR(f.fuse({at(1, 0)}, {{15, 10}})[0].position.x, 1, 1e-4);
  // Network 30 px down, LK 0: 0.30 IOD apart, the network's reading.
  EXPECT_NEAR(f.fuse({at(0, 0)}, {{10, 40}})[0].position.y, 30, 1e-4);
  // 11 px = 0.11 IOD: halfway between 0.06 and 0.16, so half of the difference.
  EXPECT_NEAR(f.fuse({at(0, 0)}, {{10, 21}})[0].position.y, 5.5, 1e-4);
}

TEST(LandmarkFusion, HeldPointTakesTheNetworkAndBeforeCalibrationNothingChanges) {
  LandmarkFusionOptions o;
  o.points.clear();
  o.networkGain = 1;
  LandmarkFusion f(o);
  f.reset({{0, 0}}, kIodPx);
  EXPECT_NEAR(f.fuse({at(0, 0)}, {{50, 50}})[0].position.x, 0, 1e-6);  // no network neutral yet
  f.addNeutral({{10, 10}});
  f.addNeutral({{12, 10}});  // mean 11
  const auto held = f.fuse({at(0, 0, TrackedPoint::Source::Held)}, {{12, 10}});
  EXPECT_NEAR(held[0].position.x, 1, 1e-4);  // 1 px past the mean, though inside the dead zone
  EXPECT_GE(held[0].confidence, 0.5f);
}

TEST(LandmarkFusion, OnlyTheListedPointsAreFused) {
  LandmarkFusionOptions o;
  o.points = {1};
  o.networkGain = 1;
  LandmarkFusion f(o);
  f.reset({{0, 0}, {0, 0}}, kIodPx);
  f.addNeutral({{0, 0}, {0, 0}});
  const auto out = f.fuse({at(0, 0), at(0, 0)}, {{0, 40}, {0, 40}});
  EXPECT_NEAR(out[0].position.y, 0, 1e-6);
  EXPECT_NEAR(out[1].position.y, 40, 1e-4);
}

}  // namespace
}  // namespace fc
