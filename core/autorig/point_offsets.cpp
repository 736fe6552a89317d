#include "core/autorig/auto_place.h"

namespace fc {

// Made by `fc_autorig_report --split train --calibrate` on the population's training faces
// (their landmarks.json vertices against the network's points, every view): the mean move,
// in the face frame of each view (eye distance units), from the network's pixel to the true
// vertex's projection. Test faces were not used.
const std::vector<Eigen::Vector2d>& autoPlacePointOffsets() {
  static const std::vector<Eigen::Vector2d> offsets = {
      {-0.0114, -0.0253},  // eyebrow_outer_right (80 views)
      {-0.0197, -0.0844},  // eyebrow_inner_right (80 views)
      {0.0267, -0.0812},  // eyebrow_inner_left (80 views)
      {0.0079, -0.0179},  // eyebrow_outer_left (80 views)
      {-0.0360, -0.0166},  // eye_outer_corner_right (80 views)
      {0.0169, -0.0140},  // eye_inner_corner_right (80 views)
      {-0.0147, -0.0103},  // eye_inner_corner_left (80 views)
      {0.0349, -0.0109},  // eye_outer_corner_left (80 views)
      {-0.0062, -0.0046},  // mouth_corner_right (80 views)
      {0.0019, -0.0026},  // upper_lip_outer_mid (80 views)
      {0.0142, -0.0055},  // mouth_corner_left (80 views)
      {0.0024, 0.0215},  // lower_lip_outer_mid (80 views)
      {0.0167, -0.0214},  // upper_eyelid_right (80 views)
      {-0.0191, -0.0179},  // upper_eyelid_left (80 views)
      {0.0429, -0.0053},  // lower_eyelid_right (80 views)
      {-0.0433, -0.0018},  // lower_eyelid_left (80 views)
  };
  return offsets;
}

}  // namespace fc
