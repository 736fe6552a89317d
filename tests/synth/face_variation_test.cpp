// Controlled face variations do what their names say, by the stated amount, and nothing else.
#include "core/synth/face_variation.h"

#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <string>

#include <unistd.h>

namespace fc {
namespace {

constexpr int kNoseTip = 1, kEyeOuterR = 33, kEyeInnerR = 133, kEyeOuterL = 263, kChin = 152, kMouthR = 61,
              kMouthL = 291;

class FaceVariationTest : public ::testing::Test {
 protected:
  FaceVariationTest() : face(loadAvatarMesh(builtinAvatarPath("astronaut_face"))), rest(face.positions()) {}
  // One folder per process: ctest -j runs this fixture's tests in parallel processes, and one
  // test's clean-up removed the textures another was reading (a CI failure at line 65).
  std::filesystem::path work =
      std::filesystem::temp_directory_path() / ("fc_face_variation_test-" + std::to_string(::getpid()));
  AvatarMesh face;
  Positions rest;
  ~FaceVariationTest() override { std::filesystem::remove_all(work); }
};

TEST_F(FaceVariationTest, WidthAndDepthScaleTheirAxisOnly) {
  const Positions wide = applyFaceVariation(face, faceVariation("wide"), work).positions();
  const double w0 = rest.col(0).maxCoeff() - rest.col(0).minCoeff();
  EXPECT_NEAR((wide.col(0).maxCoeff() - wide.col(0).minCoeff()) / w0, 1.15, 1e-6);
  EXPECT_NEAR((wide.col(1) - rest.col(1)).cwiseAbs().maxCoeff(), 0, 1e-9);
  const Positions flat = applyFaceVariation(face, faceVariation("flat"), work).positions();
  const double d0 = rest.col(2).maxCoeff() - rest.col(2).minCoeff();
  EXPECT_NEAR((flat.col(2).maxCoeff() - flat.col(2).minCoeff()) / d0, 0.85, 1e-6);
}

TEST_F(FaceVariationTest, NoseLengthMovesTheNoseNotTheEyesOrChin) {
  const Positions longer = applyFaceVariation(face, faceVariation("long_nose"), work).positions();
  const Positions shorter = applyFaceVariation(face, faceVariation("short_nose"), work).positions();
  EXPECT_GT(longer(kNoseTip, 2) - rest(kNoseTip, 2), 2.0) << "the tip comes forward by millimetres";
  EXPECT_LT(shorter(kNoseTip, 2) - rest(kNoseTip, 2), -2.0);
  for (int v : {kEyeOuterR, kEyeOuterL, kChin, kMouthR, kMouthL})
    EXPECT_LT((longer.row(v) - rest.row(v)).norm(), 0.3) << "vertex " << v;
}

TEST_F(FaceVariationTest, JawWidthWidensBelowTheMouthOnly) {
  const Positions jaw = applyFaceVariation(face, faceVariation("wide_jaw"), work).positions();
  EXPECT_LT((jaw.row(kEyeOuterR) - rest.row(kEyeOuterR)).norm(), 1e-9);
  // The lowest outline vertices on either side of the chin move outward.
  int moved = 0;
  const double mouthY = 0.5 * (rest(kMouthR, 1) + rest(kMouthL, 1));
  for (Eigen::Index i = 0; i < rest.rows(); ++i)
    if (rest(i, 1) < mouthY - 20 && std::abs(rest(i, 0)) > 20) moved += std::abs(jaw(i, 0)) > std::abs(rest(i, 0)) + 1;
  EXPECT_GT(moved, 5);
}

TEST_F(FaceVariationTest, SkinToneAndGlassesChangeTheTextureNotTheShape) {
  const AvatarMesh dark = applyFaceVariation(face, faceVariation("dark_skin"), work);
  const AvatarMesh glasses = applyFaceVariation(face, faceVariation("glasses"), work);
  EXPECT_NEAR((dark.positions() - rest).cwiseAbs().maxCoeff(), 0, 1e-9);
  ASSERT_NE(dark.texturePath, face.texturePath);
  const cv::Mat t0 = cv::imread(face.texturePath.string()), td = cv::imread(dark.texturePath.string()),
                tg = cv::imread(glasses.texturePath.string());
  ASSERT_FALSE(t0.empty() || td.empty() || tg.empty());
  EXPECT_LT(cv::mean(td)[2], 0.7 * cv::mean(t0)[2]);
  // Glasses: the texture around the right eye's outer corner gets darker pixels.
  const auto uv = face.mesh.texcoord2D(OpenMesh::VertexHandle(kEyeOuterR));
  const auto uvIn = face.mesh.texcoord2D(OpenMesh::VertexHandle(kEyeInnerR));
  const cv::Point c(int(0.5 * (uv[0] + uvIn[0]) * t0.cols), int((1 - 0.5 * (uv[1] + uvIn[1])) * t0.rows));
  const cv::Rect around = cv::Rect(c.x - 30, c.y - 30, 61, 61) & cv::Rect(0, 0, t0.cols, t0.rows);
  cv::Mat g0, gg;
  cv::cvtColor(t0(around), g0, cv::COLOR_BGR2GRAY);
  cv::cvtColor(tg(around), gg, cv::COLOR_BGR2GRAY);
  cv::Mat darker;
  cv::compare(gg, g0 - 60, darker, cv::CMP_LT);
  EXPECT_GT(cv::countNonZero(darker), 60);
}

TEST_F(FaceVariationTest, ShapeVariationsRefuseOtherTopologies) {
  const AvatarMesh suzanne = loadAvatarMesh(builtinAvatarPath("suzanne"));
  EXPECT_THROW(applyFaceVariation(suzanne, faceVariation("long_nose"), work), std::invalid_argument);
  EXPECT_NO_THROW(applyFaceVariation(suzanne, faceVariation("wide"), work));
  EXPECT_THROW(faceVariation("bald"), std::invalid_argument);
}

}  // namespace
}  // namespace fc
