#include "core/synth/feature_vertices.h"

#include "core/features/feature_points.h"
#include "core/mesh/builtin_avatars.h"

#include <gtest/gtest.h>

#include <fstream>

namespace fc {
namespace {

std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p;
}

TEST(FeatureVertices, AstronautNamesAllSixteenPointsInTableOrder) {
  const auto file = builtinAvatarPath("astronaut_face").parent_path() / "landmarks.json";
  const auto fv = featureVertices(file, 468);
  ASSERT_EQ(fv.size(), extendedFeaturePoints().size());
  for (size_t i = 0; i < fv.size(); ++i) EXPECT_EQ(fv[i].name, extendedFeaturePoints()[i].name);
  EXPECT_EQ(fv[kRightEyeOuter].vertex, 33);  // landmarks.json eye_outer_corner_right
  EXPECT_EQ(fv[kLeftEyeOuter].vertex, 263);
}

TEST(FeatureVertices, MissingFileMeansNoFeaturesBadFileThrows) {
  EXPECT_TRUE(featureVertices("/nonexistent/landmarks.json", 10).empty());
  const auto bad = writeTemp("fc_fv_bad.json", "{ not json");
  EXPECT_THROW(featureVertices(bad, 10), std::runtime_error);
  const auto outOfRange = writeTemp("fc_fv_range.json", R"({"landmarks": {"eye_outer_corner_right": 99}})");
  EXPECT_THROW(featureVertices(outOfRange, 10), std::runtime_error);
  const auto partial = writeTemp("fc_fv_partial.json", R"({"landmarks": {"mouth_corner_left": 3}})");
  const auto fv = featureVertices(partial, 10);
  ASSERT_EQ(fv.size(), 1u);
  EXPECT_EQ(fv[0].vertex, 3);
  for (const auto& p : {bad, outOfRange, partial}) std::filesystem::remove(p);
}

}  // namespace
}  // namespace fc
