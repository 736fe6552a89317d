// Lip-colour mouth search on the astronaut (in the repo): it finds her lips from a
// misplaced start, and leaves grey images alone.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/detect/face_model_training.h"
#include "core/detect/lip_colour.h"

namespace fc {
namespace {

double mouthError(const std::vector<cv::Point2f>& p, const std::vector<cv::Point2f>& truth) {
  double s = 0;
  for (int i = 8; i < 12; ++i) s += cv::norm(p[i] - truth[i]);
  return s / 4 / cv::norm(truth[4] - truth[7]);
}

TEST(LipColour, PullsAMisplacedMouthTowardsTheLips) {
  const LabelledFacePhoto a = astronautTrainingPhoto();
  std::vector<cv::Point2f> p = a.feature;
  // The mouth 12 % of the eye distance too low and 20 % too wide, as a mean shape may put it.
  const float iod = float(cv::norm(a.feature[4] - a.feature[7]));
  const cv::Point2f c = (p[8] + p[10]) * 0.5f;
  for (int i = 8; i < 12; ++i) p[i] = c + (p[i] - c) * 1.2f + cv::Point2f(0, 0.12f * iod);
  const double before = mouthError(p, a.feature);
  const auto r = refineMouthByLipColour(a.bgr, p);
  const double after = mouthError(p, a.feature);
  std::cout << "astronaut mouth error / IOD: " << before << " -> " << after << " (width ratio " << r.widthRatio << ")\n";
  ASSERT_TRUE(r.found);
  EXPECT_LT(after, 0.75 * before);
}

TEST(LipColour, LeavesGreyImagesAlone) {
  const LabelledFacePhoto a = astronautTrainingPhoto();
  cv::Mat grey;
  cv::cvtColor(a.bgr, grey, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point2f> p = a.feature;
  EXPECT_FALSE(refineMouthByLipColour(grey, p).found);
  EXPECT_EQ(p, a.feature);
}

}  // namespace
}  // namespace fc
