#include "core/features/feature_points.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace fc {
namespace {

TEST(FeaturePoints, TwelveMajorWithUniqueIdsAndNames) {
  std::set<std::string> ids, names;
  for (const auto& f : majorFeaturePoints()) {
    ids.insert(f.mpeg4Id);
    names.insert(f.name);
  }
  EXPECT_EQ(ids.size(), 12u);
  EXPECT_EQ(names.size(), 12u);
}

TEST(FeaturePoints, MirrorIsAnInvolutionSwappingSides) {
  const auto& t = extendedFeaturePoints();
  for (size_t i = 0; i < t.size(); ++i) {
    const int m = t[i].mirror;
    ASSERT_GE(m, 0);
    ASSERT_LT(m, int(t.size()));
    EXPECT_EQ(t[m].mirror, int(i)) << t[i].name;
    const std::string a = t[i].name, b = t[m].name;
    const bool midline = a.find("_right") == std::string::npos && a.find("_left") == std::string::npos;
    if (midline) {
      EXPECT_EQ(m, int(i));
    } else {
      EXPECT_NE(a.find("_right") != std::string::npos, b.find("_right") != std::string::npos) << a << " vs " << b;
    }
  }
}

TEST(FeaturePoints, LookupByNameOrMpeg4Id) {
  EXPECT_EQ(findFeaturePoint("3.12"), kRightEyeOuter);
  EXPECT_EQ(findFeaturePoint("eye_outer_corner_left"), kLeftEyeOuter);
  EXPECT_FALSE(findFeaturePoint("nose"));
}

}  // namespace
}  // namespace fc
