// The stabilised frame's scale (StabilisedFaceOptions::iodPx, session 14): with the width rule the
// eye distance in the frame follows the face box; with iodPx it is the same on every face.
#include "core/clone/stabilised_face.h"
#include "core/features/feature_points.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace fc {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// A cylinder 600 mm in front of a 640×480 camera, its box and its outer eye corners `iodPx` apart.
struct Scene {
  PinholeCamera cam = PinholeCamera::forImage(640, 480);
  CylinderModel cylinder;
  HeadPose pose;
  cv::Rect2d box{240, 160, 160, 180};
  std::vector<cv::Point2f> points;
  explicit Scene(float iodPx) : points(extendedFeaturePoints().size(), cv::Point2f(kNaN, kNaN)) {
    pose.translation = Eigen::Vector3d(0, 0, 600);
    points[size_t(kRightEyeOuter)] = cv::Point2f(320 - iodPx / 2, 230);
    points[size_t(kLeftEyeOuter)] = cv::Point2f(320 + iodPx / 2, 230);
  }
  double stabilisedIod(const StabilisedFaceOptions& o) const {
    const StabilisedFace f(cylinder, pose, cam, box, points, nullptr, o);
    return cv::norm(f.toStabilised(points[size_t(kRightEyeOuter)]) - f.toStabilised(points[size_t(kLeftEyeOuter)]));
  }
};

TEST(StabilisedFaceScale, TheWidthRuleFollowsTheBoxTheEyeDistanceRuleDoesNot) {
  StabilisedFaceOptions widthRule;  // iodPx = 0: the box plus margins is 192 px wide
  ASSERT_EQ(widthRule.iodPx, 0);
  // The same box, faces whose eyes are 60 and 75 image px apart: the width rule scales both
  // by the box, so their eye distances in the frame differ as in the image.
  const double a = Scene(60).stabilisedIod(widthRule), b = Scene(75).stabilisedIod(widthRule);
  EXPECT_NEAR(b / a, 75.0 / 60.0, 0.01);
  StabilisedFaceOptions byEyes;
  byEyes.iodPx = 105;
  EXPECT_NEAR(Scene(60).stabilisedIod(byEyes), 105, 0.5);
  EXPECT_NEAR(Scene(75).stabilisedIod(byEyes), 105, 0.5);
  // The frame still spans the box plus margins, at the finer scale.
  const StabilisedFace f(Scene(60).cylinder, Scene(60).pose, Scene(60).cam, Scene(60).box, Scene(60).points, nullptr, byEyes);
  EXPECT_NEAR(f.size().width, 160 * 1.3 * 105 / 60, 1.5);
}

TEST(StabilisedFaceScale, EyeCornersFarOffTheBoxDoNotMakeAHugeOrTinyFrame) {
  StabilisedFaceOptions byEyes;
  byEyes.iodPx = 105;
  // Eyes found 5 px apart in a 160 px box (a bad start): at most twice the width rule's scale.
  const StabilisedFace tiny(Scene(5).cylinder, Scene(5).pose, Scene(5).cam, Scene(5).box, Scene(5).points, nullptr, byEyes);
  EXPECT_LE(tiny.size().width, 2 * 192 + 1);
  const StabilisedFace wide(Scene(600).cylinder, Scene(600).pose, Scene(600).cam, Scene(600).box, Scene(600).points, nullptr,
                            byEyes);
  EXPECT_GE(wide.size().width, 192 / 2 - 1);
}

}  // namespace
}  // namespace fc
