// framesToRecover: the "to recover" column of docs/head-pose.md, shared by the synthetic
// evaluation and `facecloner track --scene`.
#include "core/track/pose_accuracy.h"

#include <gtest/gtest.h>

namespace fc {
namespace {

TEST(FramesToRecover, CountsFramesAfterTheOccluderUntilTheErrorIsBack) {
  // Mean error 0.8° before the occluder: the bound is max(1°, 1.2°) = 1.2°.
  const std::vector<double> err{0.6, 1.0, 0.8, 5, 6, 4, 3, 1.1, 0.5};
  const std::vector<bool> occ{false, false, false, true, true, false, false, false, false};
  const std::vector<bool> lost(err.size(), false);
  EXPECT_EQ(framesToRecover(err, lost, occ), 2);  // frames 5, 6 too far off; 7 within
}

TEST(FramesToRecover, LostFramesDoNotCountAsRecoveredAndNeverIsMinusOne) {
  const std::vector<double> err{0.2, 0.2, 9, 0.3, 0.3, 0.3};
  const std::vector<bool> occ{false, false, true, false, false, false};
  EXPECT_EQ(framesToRecover(err, {false, false, false, true, false, false}, occ), 1);
  EXPECT_EQ(framesToRecover({0.2, 0.2, 9, 7, 8, 9}, std::vector<bool>(6, false), occ), -1);
  EXPECT_EQ(framesToRecover(err, std::vector<bool>(6, false), std::vector<bool>(6, false)), -1);  // no occluder
}

}  // namespace
}  // namespace fc
