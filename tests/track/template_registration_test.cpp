// One Gauss–Newton registration (paper eqs. 1, 2, 5) on the exact model: a textured
// cylinder drawn at two known poses.
#include "core/track/cylinder_template.h"
#include "core/track/synthetic_face_sequence.h"
#include "core/track/template_registration.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace fc {
namespace {

struct Scene {
  PinholeCamera cam = PinholeCamera::forImage(320, 240);
  CylinderModel model{75, 90};
  ProjectedFace cylinder;
  cv::Mat background;
  Scene() {
    cv::Mat texture(256, 256, CV_8UC3);
    cv::RNG(5).fill(texture, cv::RNG::UNIFORM, 0, 255);
    cv::GaussianBlur(texture, texture, cv::Size(0, 0), 2.5);
    cv::normalize(texture, texture, 0, 255, cv::NORM_MINMAX);
    cylinder = makeProjectedCylinder(texture, model.radius, model.halfHeight, 80);
    background = trackingTestBackground(cv::Size(320, 240), 11);
  }
  cv::Mat draw(const HeadPose& p) const {
    cv::Mat f = background.clone();
    drawProjectedFace(cylinder, p, cam, f);
    return f;
  }
  TrackingPyramid pyramid(const cv::Mat& f, const HeadPose& around) const {
    return buildTrackingPyramid(f, cam, 3, projectedFaceRect(model, around, cam, 40));
  }
};

const HeadPose kStart = HeadPose::fromEuler({}, {0, 0, 650});
const HeadPose kMoved = HeadPose::fromEuler({5, -3, 2}, {6, -4, 660});

TEST(TemplateRegistration, RecoversAKnownMotionOnTheExactModel) {
  const Scene s;
  const CylinderTemplate tpl = sampleCylinderTemplate(s.pyramid(s.draw(kStart), kStart), s.model, kStart);
  ASSERT_GT(tpl.levels[0].points.size(), 500u);
  const RegistrationResult r = registerTemplate(tpl, s.pyramid(s.draw(kMoved), kStart), kStart);
  EXPECT_LT(rotationErrorDeg(r.pose, kMoved), 0.3);
  EXPECT_LT((r.pose.translation - kMoved.translation).norm(), 3.0);
  EXPECT_GT(r.quality, 0.8);
  // Without the Gauss–Newton steps the error would be the whole motion.
  EXPECT_GT(rotationErrorDeg(kStart, kMoved), 5.0);
}

TEST(TemplateRegistration, RobustWeightsIgnoreAnOccluderAndPointAtIt) {
  const Scene s;
  const CylinderTemplate tpl = sampleCylinderTemplate(s.pyramid(s.draw(kStart), kStart), s.model, kStart);
  cv::Mat frame = s.draw(kMoved);
  const cv::Rect face = projectedFaceRect(s.model, kMoved, s.cam, 0);
  const cv::Rect occluder(face.x + face.width / 2, face.y, face.width / 2, face.height * 6 / 10);  // 30 %
  cv::rectangle(frame, occluder, cv::Scalar(90, 140, 200), cv::FILLED);
  const RegistrationResult r = registerTemplate(tpl, s.pyramid(frame, kStart), kStart);
  EXPECT_LT(rotationErrorDeg(r.pose, kMoved), 0.6);
  EXPECT_LT(r.quality, 0.85) << "the occluded share shows in the quality";
  EXPECT_GT(r.quality, 0.5);
  ASSERT_FALSE(r.outlierPixels.empty());
  int inside = 0;
  const cv::Rect grown(occluder.x - 3, occluder.y - 3, occluder.width + 6, occluder.height + 6);
  for (const auto& p : r.outlierPixels) inside += grown.contains(cv::Point(p));
  EXPECT_GT(double(inside) / r.outlierPixels.size(), 0.8);
}

TEST(TemplateRegistration, AnUnrelatedImageScoresAsLost) {
  const Scene s;
  const CylinderTemplate tpl = sampleCylinderTemplate(s.pyramid(s.draw(kStart), kStart), s.model, kStart);
  cv::Mat noise(240, 320, CV_8UC3);
  cv::RNG(9).fill(noise, cv::RNG::UNIFORM, 0, 255);
  const RegistrationResult r = registerTemplate(tpl, s.pyramid(noise, kStart), kStart);
  EXPECT_LT(r.quality, 0.45);
}

}  // namespace
}  // namespace fc
