#include "core/synth/occluder.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace fc {
namespace {

cv::Mat ovalFace() {
  cv::Mat m(480, 640, CV_8U, cv::Scalar(0));
  cv::ellipse(m, {320, 240}, {70, 95}, 0, 0, 360, cv::Scalar(255), cv::FILLED);
  return m;
}

TEST(Occluder, IsPlacedToHideTheRequestedFraction) {
  const cv::Mat face = ovalFace();
  for (const double target : {0.05, 0.3, 0.5}) {
    const Occluder o = placeOccluder(face, {100, 200}, target);
    ASSERT_TRUE(o.visible);
    EXPECT_NEAR(occludedFraction(face, o), target, 0.005) << target;
    EXPECT_GT(o.centre.x, 320) << "it comes in from the right";
  }
}

TEST(Occluder, ZeroFractionMeansNoOccluderAndTooMuchIsCapped) {
  const cv::Mat face = ovalFace();
  EXPECT_FALSE(placeOccluder(face, {100, 200}, 0).visible);
  const Occluder all = placeOccluder(face, {40, 60}, 0.99);  // a small hand cannot hide it all
  ASSERT_TRUE(all.visible);
  EXPECT_LT(occludedFraction(face, all), 0.5);
  EXPECT_FALSE(placeOccluder(cv::Mat(480, 640, CV_8U, cv::Scalar(0)), {100, 200}, 0.3).visible);
}

TEST(Occluder, DrawsOnlyInsideItsShape) {
  const Occluder o = placeOccluder(ovalFace(), {100, 200}, 0.3);
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  drawOccluder(img, o);
  const cv::Mat mask = occluderMask(img.size(), o);
  cv::Mat gray;
  cv::cvtColor(img, gray, cv::COLOR_BGR2GRAY);
  cv::Mat outside;
  cv::bitwise_not(mask, outside);
  EXPECT_EQ(cv::countNonZero(gray & outside), 0);
  EXPECT_GT(cv::mean(img, mask)[2], cv::mean(img, mask)[0]) << "skin: more red than blue";
  cv::Scalar m, sd;
  cv::meanStdDev(gray, m, sd, mask);
  EXPECT_GT(sd[0], 5.0) << "shaded and creased, not a flat blob";
}

}  // namespace
}  // namespace fc
