#include "core/track/cylinder_model.h"
#include "core/track/cylinder_template.h"
#include "core/track/frontal_face_warp.h"
#include "core/track/synthetic_face_sequence.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace fc {
namespace {

TEST(CylinderModel, RayHitLiesOnTheSurfaceAndProjectsBackToThePixel) {
  const PinholeCamera cam = PinholeCamera::forImage(640, 480);
  const CylinderFit fit = fitCylinderToFaceBox(cv::Rect2d(250, 160, 140, 160), cam);
  const HeadPose pose = HeadPose::fromEuler({20, -10, 5}, fit.pose.translation);
  int hits = 0;
  for (int v = 150; v < 330; v += 7)
    for (int u = 240; u < 400; u += 7) {
      const auto p = fit.cylinder.rayHit(pose, cam, u, v);
      if (!p) continue;
      ++hits;
      EXPECT_NEAR(std::hypot(p->x(), p->z()), fit.cylinder.radius, 1e-9);
      EXPECT_GT(fit.cylinder.facing(pose, *p), 0) << "the near side faces the camera";
      const Eigen::Vector2d back = cam.project(pose.apply(*p));
      EXPECT_NEAR(back.x(), u, 1e-6);
      EXPECT_NEAR(back.y(), v, 1e-6);
    }
  EXPECT_GT(hits, 200);
}

TEST(CylinderModel, EllipsoidalVariantHitsItsOwnSurfaceWithAConsistentNormal) {
  const PinholeCamera cam = PinholeCamera::forImage(640, 480);
  const CylinderFit fit = fitCylinderToFaceBox(cv::Rect2d(250, 160, 140, 160), cam, 150, 1.5);
  const CylinderModel& m = fit.cylinder;
  ASSERT_NEAR(m.verticalSemiAxis, 1.5 * m.halfHeight, 1e-9);
  int hits = 0;
  for (int v = 160; v < 320; v += 9)
    for (int u = 250; u < 390; u += 9) {
      const auto p = m.rayHit(fit.pose, cam, u, v);
      if (!p) continue;
      ++hits;
      const double b = m.verticalSemiAxis, r = m.radius;
      EXPECT_NEAR((p->x() * p->x() + p->z() * p->z()) / (r * r) + p->y() * p->y() / (b * b), 1.0, 1e-9);
      // The normal is perpendicular to the surface: a small step along the surface through
      // surfacePoint stays orthogonal to it.
      const double theta = std::atan2(p->x(), -p->z());
      const Eigen::Vector3d step = m.surfacePoint(theta, p->y() + 0.01) - m.surfacePoint(theta, p->y());
      EXPECT_NEAR(m.normalAt(*p).dot(step.normalized()), 0.0, 1e-3);
    }
  EXPECT_GT(hits, 100);
}

TEST(CylinderModel, MissesAboveTheHeightAndBesideTheSilhouette) {
  const PinholeCamera cam = PinholeCamera::forImage(640, 480);
  const CylinderFit fit = fitCylinderToFaceBox(cv::Rect2d(250, 160, 140, 160), cam);
  EXPECT_FALSE(fit.cylinder.rayHit(fit.pose, cam, 320, 20));   // far above
  EXPECT_FALSE(fit.cylinder.rayHit(fit.pose, cam, 200, 240));  // left of the silhouette
  EXPECT_TRUE(fit.cylinder.rayHit(fit.pose, cam, 320, 240));
}

TEST(CylinderModel, FitMakesTheSilhouetteSpanTheBox) {
  const PinholeCamera cam = PinholeCamera::forImage(640, 480);
  for (const cv::Rect2d box : {cv::Rect2d(250, 160, 140, 160), cv::Rect2d(100, 80, 60, 70)}) {
    const CylinderFit fit = fitCylinderToFaceBox(box, cam, 150);
    EXPECT_DOUBLE_EQ(fit.cylinder.radius, 75);
    EXPECT_TRUE(fit.pose.rotation.isApprox(Eigen::Quaterniond::Identity()));
    // Scan the row through the box centre for the silhouette's extent.
    const double v = box.y + box.height / 2;
    double first = 1e9, last = -1e9;
    for (double u = 0; u < 640; u += 0.25)
      if (fit.cylinder.rayHit(fit.pose, cam, u, v)) first = std::min(first, u), last = std::max(last, u);
    EXPECT_NEAR(last - first, box.width, 0.05 * box.width + 1);
    EXPECT_NEAR(0.5 * (first + last), box.x + box.width / 2, 2);
  }
}

TEST(CylinderModel, FitWithAShareSpansTheBoxCentre) {
  // boxWidthShare < 1: the silhouette spans that share of the box, centred, and the
  // cylinder's diameter is the given face width (so the distance grows as the share falls).
  const PinholeCamera cam = PinholeCamera::forImage(640, 480);
  const cv::Rect2d box(250, 160, 140, 160);
  const CylinderFit whole = fitCylinderToFaceBox(box, cam, 120);
  const CylinderFit part = fitCylinderToFaceBox(box, cam, 120, 0, 0.75);
  EXPECT_DOUBLE_EQ(part.cylinder.radius, 60);
  EXPECT_GT(part.pose.translation.z(), 1.2 * whole.pose.translation.z());
  const double v = box.y + box.height / 2;
  double first = 1e9, last = -1e9;
  for (double u = 0; u < 640; u += 0.25)
    if (part.cylinder.rayHit(part.pose, cam, u, v)) first = std::min(first, u), last = std::max(last, u);
  EXPECT_NEAR(last - first, 0.75 * box.width, 0.05 * box.width);
  EXPECT_NEAR(0.5 * (first + last), box.x + box.width / 2, 2);
}

TEST(FrontalFaceWarp, UndoesTheHeadMotionOnTheExactModel) {
  // A textured cylinder (the tracker's own model) turned by 20°: warped with its true pose,
  // it must look like the frontal view again, far closer than the unwarped frame does.
  const PinholeCamera cam = PinholeCamera::forImage(320, 240);
  cv::Mat texture(256, 256, CV_8UC3);
  cv::randu(texture, 0, 255);
  cv::GaussianBlur(texture, texture, cv::Size(0, 0), 3);
  const ProjectedFace cyl = makeProjectedCylinder(texture, 75, 90, 80);
  const HeadPose ref = HeadPose::fromEuler({}, {0, 0, 600});
  const HeadPose turned = HeadPose::fromEuler({20, 8, -5}, {10, -5, 610});
  const cv::Mat bg(240, 320, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::Mat a = bg.clone(), b = bg.clone();
  drawProjectedFace(cyl, ref, cam, a);
  drawProjectedFace(cyl, turned, cam, b);
  CylinderModel model{75, 90};
  const cv::Rect region = projectedFaceRect(model, ref, cam, 0);
  // Compare over the inner face (away from the silhouette, where resampling blurs most).
  const cv::Rect inner(region.x + region.width / 4, region.y + region.height / 4, region.width / 2, region.height / 2);
  const FrontalWarpMaps maps = frontalWarpMaps(model, ref, turned, cam, inner);
  const cv::Mat warped = warpToFrontal(b, maps);
  const double warpedErr = cv::norm(warped, a(inner), cv::NORM_L1) / inner.area() / 3;
  const double rawErr = cv::norm(b(inner), a(inner), cv::NORM_L1) / inner.area() / 3;
  EXPECT_LT(warpedErr, 6.0);
  EXPECT_GT(rawErr, 3 * warpedErr);
}

}  // namespace
}  // namespace fc
