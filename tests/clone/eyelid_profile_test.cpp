// eyelid_profile.h on drawn eyes: a dark band between the lids on brighter, faintly textured
// skin, drawn at 8× and area-averaged down (so its edges are blurred over a pixel or two, as a
// warped camera image is), closed either by squeezing its content (a rendered eye) or by
// covering it from above (a real lid). The lids' shifts must come back to a fraction of a pixel.
#include "core/clone/eyelid_profile.h"

#include "core/features/feature_points.h"

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace fc {
namespace {

constexpr double kUpper = 30, kLower = 40;  // neutral lid rows (a 10-pixel gap, as at the stabilised width)
constexpr double kEyeX[2] = {40, 80};       // the right and left eyes' columns

enum class Closing { Squeeze, Cover };

// Skin 170 with a faint horizontal texture; between the lids (moved by d and e) the eye: darker
// at the top (lashes) with `squeeze`, uniform with `cover` (whose content stays put).
cv::Mat drawEyes(double d, double e, Closing how) {
  constexpr int k = 8;
  cv::Mat big(64 * k, 120 * k, CV_8U);
  const double g0 = kLower - kUpper;
  for (int Y = 0; Y < big.rows; ++Y) {
    const double y = (Y + 0.5) / k - 0.5;
    const double top = kUpper + d, bottom = kLower + e;
    double v = 170 + 6 * std::sin(y * 1.3);
    if (y >= top && y <= bottom) {
      if (how == Closing::Squeeze) {
        const double y0 = kUpper + (y - top) * g0 / std::max(1e-6, bottom - top);  // the content's neutral row
        v = 40 + 50 * (y0 - kUpper) / g0;
      } else {
        v = 60;
      }
    }
    big.row(Y).setTo(cv::Scalar(v));
  }
  cv::Mat small;
  cv::GaussianBlur(big, big, cv::Size(), 0.7 * k);
  cv::resize(big, small, cv::Size(120, 64), 0, 0, cv::INTER_AREA);
  return small;
}

std::vector<cv::Point2f> neutralPoints() {
  std::vector<cv::Point2f> p(extendedFeaturePoints().size(), cv::Point2f(NAN, NAN));
  p[size_t(kRightEyeOuter)] = {float(kEyeX[0] - 10), float(0.5 * (kUpper + kLower))};
  p[size_t(kRightEyeOuter + 1)] = {float(kEyeX[0] + 10), float(0.5 * (kUpper + kLower))};
  p[size_t(kLeftEyeOuter - 1)] = {float(kEyeX[1] - 10), float(0.5 * (kUpper + kLower))};
  p[size_t(kLeftEyeOuter)] = {float(kEyeX[1] + 10), float(0.5 * (kUpper + kLower))};
  for (int eye = 0; eye < 2; ++eye) {
    p[size_t(kMajorFeatureCount + eye)] = {float(kEyeX[eye]), float(kUpper)};
    p[size_t(kMajorFeatureCount + 2 + eye)] = {float(kEyeX[eye]), float(kLower)};
  }
  return p;
}

TEST(EyelidProfile, SqueezedEyeClosingReadsBothLidsWithinAQuarterOfAPixel) {
  EyelidProfile lids;
  lids.reset(drawEyes(0, 0, Closing::Squeeze), neutralPoints());
  // A blink in which the lower lid rises a little, then a lift of both lids.
  for (const auto& [d, e] : {std::pair<double, double>{1.5, -0.2}, {3.0, -0.4}, {4.5, -0.6}, {6.0, -0.8},
                             {-1.0, -1.0}}) {
    const auto r = lids.read(drawEyes(d, e, Closing::Squeeze), 0);
    ASSERT_TRUE(r.valid);
    EXPECT_NEAR(r.upperShiftPx, d, 0.25) << d << " " << e;
    EXPECT_NEAR(r.lowerShiftPx, e, 0.25) << d << " " << e;
  }
}

TEST(EyelidProfile, CoveredEyeClosingReadsTheUpperLidAndAShutEyeLidOnLid) {
  EyelidProfile lids;
  lids.reset(drawEyes(0, 0, Closing::Cover), neutralPoints());
  for (double d : {2.0, 4.0, 6.0}) {
    const auto r = lids.read(drawEyes(d, 0, Closing::Cover), 1);
    ASSERT_TRUE(r.valid);
    EXPECT_NEAR(r.upperShiftPx, d, 0.25) << d;
    EXPECT_NEAR(r.lowerShiftPx, 0, 0.25) << d;
  }
  // Shut: no band left, the upper lid is read on the lower (the whole gap).
  const auto shut = lids.read(drawEyes(kLower - kUpper, 0, Closing::Cover), 1);
  ASSERT_TRUE(shut.valid);
  EXPECT_NEAR(shut.upperShiftPx, kLower - kUpper, 1.0);
}

// A brow raise stretches the lid: its margin blurs and the upper step fades, while the eye
// stays open and dark. Drawn: the skin just above the upper lid darkened to 105 (the step 170 →
// 60 becomes 170 → 105 → 60, each part under 0.8 of the neutral step). The fading alone read the
// eye shut (the whole gap); the dark band between the lids says it is open.
TEST(EyelidProfile, AFadedUpperStepOverADarkOpeningIsNotReadShut) {
  const cv::Mat neutral = drawEyes(0, 0, Closing::Cover);
  cv::Mat stretched = neutral.clone();
  stretched.rowRange(int(kUpper) - 3, int(kUpper)).setTo(cv::Scalar(105));
  EyelidOptions old;
  old.darkBandWhenFaded = false;
  EyelidProfile before(old), now;
  before.reset(neutral, neutralPoints());
  now.reset(neutral, neutralPoints());
  const auto r0 = before.read(stretched, 1), r1 = now.read(stretched, 1);
  ASSERT_TRUE(r0.valid && r1.valid);
  EXPECT_GT(r0.upperShiftPx, 0.8 * (kLower - kUpper)) << "the drawing no longer fades the step";
  EXPECT_NEAR(r1.upperShiftPx, 0, 1.0);
  EXPECT_NEAR(r1.lowerShiftPx, 0, 0.25);
  // Shut by covering, the opening is skin: still read lid on lid.
  const auto shut = now.read(drawEyes(kLower - kUpper, 0, Closing::Cover), 1);
  ASSERT_TRUE(shut.valid);
  EXPECT_NEAR(shut.upperShiftPx, kLower - kUpper, 1.0);
}

TEST(EyelidProfile, MeasureMovesOnlyTheLidPointsAndFollowsTheCornersSideways) {
  EyelidProfile lids;
  const auto neutral = neutralPoints();
  lids.reset(drawEyes(0, 0, Closing::Squeeze), neutral);
  std::vector<TrackedPoint> pts(neutral.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    pts[i].position = neutral[i] + cv::Point2f(0.5f, 0);  // LK saw the whole eye 0.5 px to the right
    pts[i].confidence = std::isfinite(neutral[i].x) ? 1.f : 0.f;
  }
  lids.measure(drawEyes(3, 0, Closing::Squeeze), pts);
  for (int eye = 0; eye < 2; ++eye) {
    const cv::Point2f u = pts[size_t(kMajorFeatureCount + eye)].position;
    EXPECT_NEAR(u.x, kEyeX[eye] + 0.5, 1e-4);
    EXPECT_NEAR(u.y, kUpper + 3, 0.25);
    EXPECT_NEAR(pts[size_t(kMajorFeatureCount + 2 + eye)].position.y, kLower, 0.25);
  }
  EXPECT_FLOAT_EQ(pts[size_t(kRightEyeOuter)].position.x, neutral[size_t(kRightEyeOuter)].x + 0.5f);
}

TEST(EyelidProfile, AnEyeWithoutContrastKeepsLk) {
  EyelidProfile lids;
  const auto neutral = neutralPoints();
  cv::Mat flat(64, 120, CV_8U, cv::Scalar(150));
  lids.reset(flat, neutral);
  std::vector<TrackedPoint> pts(neutral.size());
  pts[size_t(kMajorFeatureCount)].position = {1, 2};
  lids.measure(flat, pts);
  EXPECT_EQ(pts[size_t(kMajorFeatureCount)].position, cv::Point2f(1, 2));
  EXPECT_FALSE(lids.read(flat, 0).valid);
}

}  // namespace
}  // namespace fc
