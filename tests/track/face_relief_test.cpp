// The face's relief on the cylinder (core/track/face_relief.h): the surface the rays hit, its
// normals, and the file it is shipped in.
#include "core/track/cylinder_model.h"
#include "core/track/face_relief.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace fc {
namespace {

// A relief with a nose-like bump: h = 0.2·exp(−(θ² / 0.1 + η² / 0.2)) − 0.1.
std::shared_ptr<const FaceRelief> bumpRelief() {
  auto r = std::make_shared<FaceRelief>();
  r->cols = 91, r->rows = 97, r->thetaMax = M_PI / 2, r->etaMax = 1.2;
  for (int y = 0; y < r->rows; ++y)
    for (int x = 0; x < r->cols; ++x) {
      const double t = -r->thetaMax + 2 * r->thetaMax * x / (r->cols - 1), e = -r->etaMax + 2 * r->etaMax * y / (r->rows - 1);
      r->h.push_back(float(0.2 * std::exp(-(t * t / 0.1 + e * e / 0.2)) - 0.1));
    }
  r->minOffset = *std::min_element(r->h.begin(), r->h.end());
  r->maxOffset = *std::max_element(r->h.begin(), r->h.end());
  return r;
}

TEST(FaceRelief, RaysHitTheReliefAndProjectBackToTheirPixels) {
  const PinholeCamera cam = PinholeCamera::forImage(640, 480);
  CylinderFit fit = fitCylinderToFaceBox(cv::Rect2d(250, 160, 140, 160), cam);
  fit.cylinder.relief = bumpRelief();
  const CylinderModel& m = fit.cylinder;
  const HeadPose pose = HeadPose::fromEuler({25, -10, 5}, fit.pose.translation);
  int hits = 0, onBump = 0;
  for (int v = 150; v < 330; v += 6)
    for (int u = 240; u < 400; u += 6) {
      const auto p = m.rayHit(pose, cam, u, v);
      if (!p) continue;
      ++hits;
      const double theta = std::atan2(p->x(), -p->z()), eta = p->y() / m.halfHeight;
      const double expected = m.radius * (1 + m.relief->at(theta, eta));
      // On the surface to a hundredth of a millimetre (the bisection's resolution).
      EXPECT_NEAR(std::hypot(p->x(), p->z()), expected, 0.02) << u << "," << v;
      onBump += m.relief->at(theta, eta) > 0.05;
      const Eigen::Vector2d back = cam.project(pose.apply(*p));
      EXPECT_NEAR(back.x(), u, 1e-6);
      EXPECT_NEAR(back.y(), v, 1e-6);
      // surfacePoint and rayHit describe the same surface.
      EXPECT_LT((m.surfacePoint(theta, p->y()) - *p).norm(), 0.05);
    }
  EXPECT_GT(hits, 300);
  EXPECT_GT(onBump, 10) << "some rays meet the bump";
}

TEST(FaceRelief, ANormalIsTheSurfacesAndAConstantReliefIsAWiderCylinder) {
  auto flat = std::make_shared<FaceRelief>(*bumpRelief());
  std::fill(flat->h.begin(), flat->h.end(), 0.1f);
  flat->minOffset = flat->maxOffset = 0.1f;
  CylinderModel wide;
  wide.radius = 60, wide.halfHeight = 90, wide.relief = flat;
  CylinderModel plain;
  plain.radius = 66, plain.halfHeight = 90;
  const PinholeCamera cam = PinholeCamera::forImage(640, 480);
  HeadPose pose;
  pose.translation = {0, 0, 600};
  for (int u = 280; u < 360; u += 10) {
    const auto a = wide.rayHit(pose, cam, u, 240), b = plain.rayHit(pose, cam, u, 240);
    ASSERT_TRUE(a && b);
    EXPECT_LT((*a - *b).norm(), 0.02);
    EXPECT_LT((wide.normalAt(*a) - plain.normalAt(*b)).norm(), 1e-3);
  }
  // On the bump the normal leans away from its top, as the gradient says.
  CylinderModel bump;
  bump.radius = 60, bump.halfHeight = 90, bump.relief = bumpRelief();
  const Eigen::Vector3d side = bump.surfacePoint(0.3, 0);
  EXPECT_GT(bump.normalAt(side).x(), std::sin(0.3) + 0.05) << "steeper than the cylinder's normal there";
  const Eigen::Vector3d top = bump.surfacePoint(0, 0);
  EXPECT_NEAR(bump.normalAt(top).z(), -1, 1e-3);
}

TEST(FaceRelief, TheShippedReliefIsAFace) {
  const auto r = defaultFaceRelief();
  ASSERT_TRUE(r) << "resources/track/face_relief.yml is missing";
  // The nose stands out of the cheeks, the eye sockets fall back behind the nose's bridge.
  const double nose = r->at(0, 0.1), cheek = r->at(0.6, 0.1), eye = r->at(0.45, -0.19), bridge = r->at(0, -0.19);
  EXPECT_GT(nose, cheek + 0.15);
  EXPECT_GT(bridge, eye + 0.1);
  // The span centre is on the surface: the cylinder's front is the face's there.
  EXPECT_NEAR(r->at(0, 0), 0, 0.05);
}

TEST(FaceRelief, TurningTheFaceTurnsItsRelief) {
  const auto frontal = defaultFaceRelief();
  ASSERT_TRUE(frontal && frontal->face);
  // Turned 10° about the head's y axis, about the front point (the nose, which stays): one
  // cheek comes forward, the other falls back, where the frontal face is symmetric.
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const FaceRelief turned = orientedRelief(frontal->face, yaw, 1.3);
  const double frontAsym = frontal->at(0.6, 0.1) - frontal->at(-0.6, 0.1);
  const double turnedAsym = turned.at(0.6, 0.1) - turned.at(-0.6, 0.1);
  EXPECT_LT(std::abs(frontAsym), 0.03) << "the mean face is nearly symmetric";
  EXPECT_GT(std::abs(turnedAsym - frontAsym), 0.05) << "turning it made it lopsided";
  EXPECT_NEAR(turned.at(0, 0.1), frontal->at(0, 0.1), 0.03) << "the nose, next to the pivot, stays";
  // The identity leaves it as it is.
  const FaceRelief same = orientedRelief(frontal->face, Eigen::Matrix3d::Identity(), 1.3);
  EXPECT_NEAR(same.at(0.2, 0.3), frontal->at(0.2, 0.3), 1e-6);
}

TEST(FaceRelief, AMalformedFileIsRefusedWithItsName) {
  const auto dir = std::filesystem::temp_directory_path() / "fc_face_relief_test";
  std::filesystem::create_directories(dir);
  EXPECT_THROW(readMeanFace(dir / "missing.yml"), std::runtime_error);
  const auto bad = dir / "bad.yml";
  std::ofstream(bad) << "%YAML:1.0\n---\nfaces: 3\n";
  try {
    readMeanFace(bad);
    FAIL() << "accepted a mean face without vertices";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yml"), std::string::npos) << e.what();
  }
  const auto frontal = defaultFaceRelief();
  ASSERT_TRUE(frontal && frontal->face);
  const auto round = dir / "round.yml";
  writeMeanFace(round, *frontal->face);
  const MeanFace back = readMeanFace(round);
  ASSERT_EQ(back.vertices.size(), frontal->face->vertices.size());
  EXPECT_LT((back.vertices[4] - frontal->face->vertices[4]).norm(), 1e-12);
  // A triangle naming a vertex that is not there.
  MeanFace broken = back;
  broken.triangles[0][1] = 9999;
  writeMeanFace(round, broken);
  EXPECT_THROW(readMeanFace(round), std::runtime_error);
}

}  // namespace
}  // namespace fc
