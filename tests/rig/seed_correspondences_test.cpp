#include "core/features/feature_points.h"
#include "core/rig/rig_error.h"
#include "core/rig/seed_correspondences.h"
#include "tests/rig/rig_test_util.h"

#include <gtest/gtest.h>

#include <fstream>

namespace fc {
namespace {

using nlohmann::json;

json defaultLandmarks() {
  std::ifstream in(landmarksPathFor(test::defaultAvatarPath()));
  return json::parse(in);
}

TEST(SeedCorrespondences, DefaultAvatarGivesTwelveMajorPointsThenEyelids) {
  const auto corr = test::defaultCorrespondences();
  ASSERT_EQ(corr.size(), 16u);
  for (int k = 0; k < 16; ++k) EXPECT_EQ(corr[size_t(k)].feature, k);
  EXPECT_EQ(corr[4].vertex, 33);   // 3.12 right eye outer corner (MediaPipe 33)
  EXPECT_EQ(corr[10].vertex, 291); // 8.3 left mouth corner
  EXPECT_EQ(seedCorrespondences(468, defaultLandmarks(), false).size(), 12u);
}

TEST(SeedCorrespondences, ErrorsNameTheLandmark) {
  auto expectField = [](const json& j, const std::string& field) {
    try {
      seedCorrespondences(468, j);
      ADD_FAILURE() << "accepted, expected " << field;
    } catch (const RigError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  };
  json j = defaultLandmarks();
  j["landmarks"].erase("mouth_corner_left");
  expectField(j, "landmarks.mouth_corner_left");
  j = defaultLandmarks();
  j["landmarks"]["eyebrow_outer_right"] = "70";
  expectField(j, "landmarks.eyebrow_outer_right");
  j = defaultLandmarks();
  j["landmarks"]["lower_lip_outer_mid"] = 468;
  expectField(j, "landmarks.lower_lip_outer_mid");
  j = defaultLandmarks();
  j["landmarks"]["eye_inner_corner_left"] = j["landmarks"]["eye_inner_corner_right"];
  expectField(j, "landmarks.eye_inner_corner_left");
  expectField(json::object(), "landmarks");
  // Eyelid points are optional.
  j = defaultLandmarks();
  j["landmarks"].erase("upper_eyelid_mid_left");
  EXPECT_EQ(seedCorrespondences(468, j).size(), 15u);
}

}  // namespace
}  // namespace fc
