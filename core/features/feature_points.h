#pragma once
// The paper's 12 major MPEG-4 feature points (paper §2; table in shared notes §2), and the
// optional eyelid points a rig may add for blinks. "Right" is the subject's right (MPEG-4).
// Shared by detection (image positions), tracking, the rig (vertex correspondences) and the
// files they write, so the order here is the order everywhere.

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace fc {

struct FeaturePointDef {
  const char* mpeg4Id;      // e.g. "3.12"
  const char* name;         // snake_case, stable: used as the key in rig and JSON files
  const char* label;        // for people ("right eye outer corner")
  int mirror;               // index of the left/right mirror point in the same table (self if on the midline)
  int ibug68;               // 1-based iBUG-68 landmark index (dlib's annotations), -1 if none
  const char* landmarkKey;  // key in an avatar's landmarks.json "landmarks" object
};

constexpr int kMajorFeatureCount = 12;

// The 12 major points, in the paper's order (index 0..11).
const std::array<FeaturePointDef, kMajorFeatureCount>& majorFeaturePoints();

// The 12 major points followed by the 4 eyelid points (3.1, 3.2, 3.3, 3.4) for blinks.
const std::vector<FeaturePointDef>& extendedFeaturePoints();

// Index in extendedFeaturePoints() of the point with this name or MPEG-4 id, if any.
std::optional<int> findFeaturePoint(const std::string& nameOrMpeg4Id);

// Indices of the eye corners used for inter-ocular normalisation (outer corners 3.12, 3.7).
constexpr int kRightEyeOuter = 4;
constexpr int kLeftEyeOuter = 7;
// The mouth corners (8.4, 8.3).
constexpr int kMouthCornerRight = 8;
constexpr int kMouthCornerLeft = 10;

}  // namespace fc
