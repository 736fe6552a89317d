#include "core/autorig/auto_place.h"

namespace fc {

// Made by `fc_autorig_report --split train --calibrate` on the population's training faces
// (their landmarks.json vertices against the network's points, every view): the mean move,
// in the face frame of each view (eye distance units), from the network's pixel to the true
// vertex's projection. Test faces were not used.
const std::vector<PointOffset>& autoPlacePointOffsets() {
  static const std::vector<PointOffset> offsets = {
      {{-0.0082, -0.0291}, {0, 0}, {0, 0}},  // eyebrow_outer_right (80 views)
      {{-0.0179, -0.0804}, {0, 0}, {0, 0}},  // eyebrow_inner_right (80 views)
      {{0.0241, -0.0786}, {0, 0}, {0, 0}},  // eyebrow_inner_left (80 views)
      {{0.0069, -0.0251}, {0, 0}, {0, 0}},  // eyebrow_outer_left (80 views)
      {{-0.0340, -0.0170}, {0, 0}, {0, 0}},  // eye_outer_corner_right (80 views)
      {{0.0187, -0.0137}, {0, 0}, {0, 0}},  // eye_inner_corner_right (80 views)
      {{-0.0151, -0.0107}, {0, 0}, {0, 0}},  // eye_inner_corner_left (80 views)
      {{0.0352, -0.0135}, {0, 0}, {0, 0}},  // eye_outer_corner_left (80 views)
      {{-0.0050, -0.0051}, {0, 0}, {0, 0}},  // mouth_corner_right (80 views)
      {{0.0001, -0.0049}, {0, 0}, {0, 0}},  // upper_lip_outer_mid (80 views)
      {{0.0118, -0.0058}, {0, 0}, {0, 0}},  // mouth_corner_left (80 views)
      {{0.0010, 0.0206}, {0, 0}, {0, 0}},  // lower_lip_outer_mid (80 views)
      {{0.0194, -0.0220}, {0, 0}, {0, 0}},  // upper_eyelid_right (80 views)
      {{-0.0197, -0.0196}, {0, 0}, {0, 0}},  // upper_eyelid_left (80 views)
      {{0.0454, -0.0047}, {0, 0}, {0, 0}},  // lower_eyelid_right (80 views)
      {{-0.0440, -0.0027}, {0, 0}, {0, 0}},  // lower_eyelid_left (80 views)
  };
  return offsets;
}

}  // namespace fc
