// One Gauss–Newton registration (paper eqs. 1, 2, 5) on the exact model: a textured
// cylinder drawn at two known poses.
#include "core/track/cylinder_template.h"
#include "core/track/synthetic_face_sequence.h"
#include "core/track/template_registration.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <iostream>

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
  TrackingPyramid pyramid(const cv::Mat& f, const HeadPose& around, double highPassPx = 0) const {
    return buildTrackingPyramid(f, cam, 3, projectedFaceRect(model, around, cam, 40), highPassPx);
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

// A light moving across the face: the moved frame's face is lit by a smooth ramp (dark on one
// side, bright on the other, ±45 grey levels across the face) that the template never saw.
// On the high-passed pyramid (σ = 3 % of the cylinder's projected width, what ChmOptions::
// highPassFaceShare uses) the registration still finds the motion; on raw intensities the
// ramp pulls it off.
TEST(TemplateRegistration, HighPassPyramidHoldsAKnownMotionUnderALightRamp) {
  const Scene s;
  const double sigma = 0.03 * s.cam.fx * 2 * s.model.radius / kStart.translation.z();
  cv::Mat lit = s.draw(kMoved);
  const cv::Rect face = projectedFaceRect(s.model, kMoved, s.cam, 0);
  for (int y = 0; y < lit.rows; ++y)
    for (int x = 0; x < lit.cols; ++x) {
      const double t = std::clamp(double(x - face.x) / face.width, 0.0, 1.0);
      const double gain = 0.55 + 0.9 * t * t;  // a light from the right, falling off to the left
      auto& px = lit.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) px[c] = cv::saturate_cast<uchar>(px[c] * gain);
    }
  const CylinderTemplate raw = sampleCylinderTemplate(s.pyramid(s.draw(kStart), kStart), s.model, kStart);
  const CylinderTemplate hp = sampleCylinderTemplate(s.pyramid(s.draw(kStart), kStart, sigma), s.model, kStart);
  const RegistrationResult withRaw = registerTemplate(raw, s.pyramid(lit, kStart), kStart);
  const RegistrationResult withHp = registerTemplate(hp, s.pyramid(lit, kStart, sigma), kStart);
  std::cout << "under the light ramp: raw " << rotationErrorDeg(withRaw.pose, kMoved) << "°, high-passed "
            << rotationErrorDeg(withHp.pose, kMoved) << "°\n";
  EXPECT_LT(rotationErrorDeg(withHp.pose, kMoved), 0.6);
  EXPECT_LT(rotationErrorDeg(withHp.pose, kMoved), rotationErrorDeg(withRaw.pose, kMoved));
  // Without the light the high-passed registration is as exact as the raw one.
  const RegistrationResult plain = registerTemplate(hp, s.pyramid(s.draw(kMoved), kStart, sigma), kStart);
  EXPECT_LT(rotationErrorDeg(plain.pose, kMoved), 0.3);
}

// A light from the side on a Lambertian face: the moved frame's brightness is scaled by
// 1 + 0.45 · nx (nx the surface normal's sideways component, which on the cylinder is the
// pixel's sideways offset over the projected radius), a change the global gain/offset cannot
// absorb. The shading field (shading_field.h, basis {1, nx, ny}) fits it and holds the motion.
TEST(TemplateRegistration, ShadingFieldHoldsAKnownMotionUnderASideLight) {
  const Scene s;
  cv::Mat lit = s.draw(kMoved);
  const cv::Rect face = projectedFaceRect(s.model, kMoved, s.cam, 0);
  const double centre = face.x + 0.5 * face.width, half = 0.5 * face.width;
  for (int y = 0; y < lit.rows; ++y)
    for (int x = 0; x < lit.cols; ++x) {
      const double nx = std::clamp((x - centre) / half, -1.0, 1.0);
      auto& px = lit.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) px[c] = cv::saturate_cast<uchar>(px[c] * (1 + 0.45 * nx));
    }
  const CylinderTemplate tpl = sampleCylinderTemplate(s.pyramid(s.draw(kStart), kStart), s.model, kStart);
  RegistrationOptions shaded;
  shaded.shading.basis = 3;
  RegistrationOptions global = shaded;
  global.shading.basis = 0;
  const RegistrationResult withGlobal = registerTemplate(tpl, s.pyramid(lit, kStart), kStart, global);
  const RegistrationResult withField = registerTemplate(tpl, s.pyramid(lit, kStart), kStart, shaded);
  std::cout << "under the side light: global gain " << rotationErrorDeg(withGlobal.pose, kMoved)
            << "°, shading field " << rotationErrorDeg(withField.pose, kMoved) << "°\n";
  EXPECT_LT(rotationErrorDeg(withField.pose, kMoved), 0.4);
  EXPECT_LT(rotationErrorDeg(withField.pose, kMoved), 0.5 * rotationErrorDeg(withGlobal.pose, kMoved));
  EXPECT_GT(withField.quality, withGlobal.quality);
  // Without the light the field changes nothing that matters.
  const RegistrationResult plain = registerTemplate(tpl, s.pyramid(s.draw(kMoved), kStart), kStart, shaded);
  EXPECT_LT(rotationErrorDeg(plain.pose, kMoved), 0.3);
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
