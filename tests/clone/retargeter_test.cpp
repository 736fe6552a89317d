// Retargeting: δv (head frame, IODs) lands on the rig's centres in mesh units with the right
// axes, mirror swaps sides, gain scales, the RBF moves the feature vertex by exactly that
// amount, and the head pose becomes the avatar's rigid transform.
#include "core/clone/retargeter.h"

#include "core/features/feature_points.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/update_rig.h"

#include <gtest/gtest.h>

namespace fc {
namespace {

constexpr int kMouthR = 8, kMouthL = 10;

struct Fixture {
  AvatarMesh mesh = loadAvatarMesh(builtinAvatarPath());
  Rig rig = makeRig(mesh, builtinAvatarPath().string(),
                    seedCorrespondences(mesh.vertexCount(), landmarksPathFor(builtinAvatarPath())), WidthRule::Constant);
  int centreOf(int feature) const {
    for (int k = 0; k < rig.featureCount(); ++k)
      if (rig.correspondences[size_t(k)].feature == feature) return k;
    return -1;
  }
};

TEST(Retargeter, HeadFrameDeltaBecomesMeshUnitsWithYAndZFlipped) {
  Fixture fx;
  Retargeter r(fx.rig, fx.mesh);
  EXPECT_NEAR(r.interOcular(), 90.0, 1.0);  // the default avatar: outer eye corners 90 units apart
  FeatureTable dv = zeroFeatureTable();
  dv.row(kMouthR) << -0.05, -0.04, 0.01;  // outward (subject's right = image left), up, away from camera
  const FeatureDisplacementsF d = r.centreDisplacements(dv, {});
  const int k = fx.centreOf(kMouthR);
  EXPECT_NEAR(d(k, 0), -0.05 * r.interOcular(), 1e-3);
  EXPECT_NEAR(d(k, 1), 0.04 * r.interOcular(), 1e-3);   // head y down → mesh y up
  EXPECT_NEAR(d(k, 2), -0.01 * r.interOcular(), 1e-3);  // head z into the scene → mesh z out of the face
  EXPECT_NEAR(d.row(fx.centreOf(kMouthL)).norm(), 0.f, 1e-6);
}

TEST(Retargeter, MirrorSwapsSidesAndGainScales) {
  Fixture fx;
  Retargeter r(fx.rig, fx.mesh);
  FeatureTable dv = zeroFeatureTable();
  dv.row(kMouthR) << -0.05, -0.04, 0;
  RetargetSettings s;
  s.mirror = true;
  s.gain = 2;
  const FeatureDisplacementsF d = r.centreDisplacements(dv, s);
  EXPECT_NEAR(d.row(fx.centreOf(kMouthR)).norm(), 0.f, 1e-6);
  EXPECT_NEAR(d(fx.centreOf(kMouthL), 0), 2 * 0.05 * r.interOcular(), 1e-3);  // reflected in x
  EXPECT_NEAR(d(fx.centreOf(kMouthL), 1), 2 * 0.04 * r.interOcular(), 1e-3);
}

TEST(Retargeter, DeformationMovesTheFeatureVertexByTheDisplacement) {
  Fixture fx;
  Retargeter r(fx.rig, fx.mesh);
  FeatureTable dv = zeroFeatureTable();
  dv.row(kMouthL) << 0.06, -0.05, 0;
  const FeatureDisplacementsF d = r.centreDisplacements(dv, {});
  PositionsF out;
  r.deform(d, out);
  const int k = fx.centreOf(kMouthL);
  const int v = fx.rig.correspondences[size_t(k)].vertex;
  const Eigen::RowVector3f moved = out.row(v) - r.deformer().restF().row(v);
  EXPECT_NEAR((moved - d.row(k)).norm(), 0.f, 1e-3f);
  EXPECT_GT(moved.norm(), 5.f);
}

TEST(Retargeter, HeadYawTurnsTheAvatarAboutItsCentreAndMirrorReversesIt) {
  Fixture fx;
  Retargeter r(fx.rig, fx.mesh);
  const HeadPose neutral = HeadPose::fromEuler({}, Eigen::Vector3d(0, 0, 500));
  const HeadPose turned = HeadPose::fromEuler({20, 0, 0}, Eigen::Vector3d(0, 0, 500));
  const Eigen::Affine3d T = r.avatarTransform(turned, neutral, 90.0, false);
  EXPECT_NEAR((T * r.restCentre() - r.restCentre()).norm(), 0, 1e-9);  // no translation: centre fixed
  EXPECT_NEAR(Eigen::AngleAxisd(T.linear()).angle() * 180 / M_PI, 20, 1e-9);
  // Positive yaw turns the nose toward the image's left (-x), in the mesh frame too (x = head x).
  const Eigen::Vector3d nose = T.linear() * Eigen::Vector3d(0, 0, 1);
  EXPECT_LT(nose.x(), -0.3);
  const Eigen::Vector3d mirrored = r.avatarTransform(turned, neutral, 90.0, true).linear() * Eigen::Vector3d(0, 0, 1);
  EXPECT_GT(mirrored.x(), 0.3);
  // Head translation is scaled from face mm to avatar units by the two IODs.
  const HeadPose moved = HeadPose::fromEuler({}, Eigen::Vector3d(10, 0, 500));
  const Eigen::Affine3d M = r.avatarTransform(moved, neutral, 45.0, false);
  EXPECT_NEAR((M.translation()).x(), 10 * r.interOcular() / 45.0, 1e-6);
}

}  // namespace
}  // namespace fc
