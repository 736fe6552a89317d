#include "core/features/feature_points.h"

namespace fc {

const std::array<FeaturePointDef, kMajorFeatureCount>& majorFeaturePoints() {
  static const std::array<FeaturePointDef, kMajorFeatureCount> table{{
      {"4.6", "eyebrow_outer_right", "right eyebrow outer end", 3, 18, "eyebrow_outer_right"},
      {"4.2", "eyebrow_inner_right", "right eyebrow inner end", 2, 22, "eyebrow_inner_right"},
      {"4.1", "eyebrow_inner_left", "left eyebrow inner end", 1, 23, "eyebrow_inner_left"},
      {"4.5", "eyebrow_outer_left", "left eyebrow outer end", 0, 27, "eyebrow_outer_left"},
      {"3.12", "eye_outer_corner_right", "right eye outer corner", 7, 37, "eye_outer_corner_right"},
      {"3.8", "eye_inner_corner_right", "right eye inner corner", 6, 40, "eye_inner_corner_right"},
      {"3.11", "eye_inner_corner_left", "left eye inner corner", 5, 43, "eye_inner_corner_left"},
      {"3.7", "eye_outer_corner_left", "left eye outer corner", 4, 46, "eye_outer_corner_left"},
      {"8.4", "mouth_corner_right", "right mouth corner", 10, 49, "mouth_corner_right"},
      {"8.1", "upper_lip_outer_mid", "upper lip middle", 9, 52, "upper_lip_outer_mid"},
      {"8.3", "mouth_corner_left", "left mouth corner", 8, 55, "mouth_corner_left"},
      {"8.2", "lower_lip_outer_mid", "lower lip middle", 11, 58, "lower_lip_outer_mid"},
  }};
  return table;
}

const std::vector<FeaturePointDef>& extendedFeaturePoints() {
  static const std::vector<FeaturePointDef> table = [] {
    std::vector<FeaturePointDef> t(majorFeaturePoints().begin(), majorFeaturePoints().end());
    // iBUG-68 upper lid midpoints are between 38/39 (right) and 44/45 (left): 38 and 45 are used.
    t.push_back({"3.2", "upper_eyelid_right", "right upper eyelid", 13, 38, "upper_eyelid_mid_right"});
    t.push_back({"3.1", "upper_eyelid_left", "left upper eyelid", 12, 45, "upper_eyelid_mid_left"});
    t.push_back({"3.4", "lower_eyelid_right", "right lower eyelid", 15, 42, "lower_eyelid_mid_right"});
    t.push_back({"3.3", "lower_eyelid_left", "left lower eyelid", 14, 47, "lower_eyelid_mid_left"});
    return t;
  }();
  return table;
}

std::optional<int> findFeaturePoint(const std::string& key) {
  const auto& t = extendedFeaturePoints();
  for (size_t i = 0; i < t.size(); ++i)
    if (key == t[i].name || key == t[i].mpeg4Id) return int(i);
  return std::nullopt;
}

}  // namespace fc
