#include "core/synth/mouth_cavity.h"

#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/synth/expression_field.h"
#include "core/synth/raster_synthetic_renderer.h"
#include "core/synth/synthetic_head.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace fc {
namespace {

const AvatarMesh& astronaut() {
  static const AvatarMesh m = loadAvatarMesh(builtinAvatarPath("astronaut_face"));
  return m;
}

TEST(MouthCavity, AddsATubeAndBackWallWithoutMovingTheHeadFrame) {
  const MouthCavity cavity;
  ASSERT_EQ(cavity.lipLoop().size(), 20u);  // the mouth hole's 20 boundary edges
  const AvatarMesh withCavity = cavity.addTo(astronaut());
  EXPECT_EQ(withCavity.vertexCount(), kFaceMeshVertexCount + 41);
  EXPECT_EQ(withCavity.faceCount(), astronaut().faceCount() + 60);
  EXPECT_TRUE(cavity.carriedBy(withCavity.vertexCount()));
  EXPECT_FALSE(cavity.carriedBy(astronaut().vertexCount()));
  // The cavity lies inside the face's bounds, so the harness's head frame is the same.
  const SyntheticHead plain(astronaut()), carried(withCavity);
  EXPECT_LT((plain.frame().meshCentre - carried.frame().meshCentre).norm(), 1e-9);
  EXPECT_EQ(plain.frame().mmPerUnit, carried.frame().mmPerUnit);
  EXPECT_THROW(cavity.addTo(loadAvatarMesh(builtinAvatarPath("suzanne"))), std::invalid_argument);
}

TEST(MouthCavity, FollowsTheDeformedLipsAndSitsBehindThem) {
  const MouthCavity cavity;
  const ExpressionField field(astronaut().positions());
  const Positions open = field.deformed({{"jaw_open", 1}});
  const Positions p = cavity.appendTo(open);
  ASSERT_EQ(p.rows(), kFaceMeshVertexCount + cavity.vertexCount());
  const int n = int(cavity.lipLoop().size());
  const double iod = field.interOcular();
  for (int k = 0; k < n; ++k) {
    const int lip = cavity.lipLoop()[size_t(k)];
    EXPECT_EQ((p.row(kFaceMeshVertexCount + k) - open.row(lip)).norm(), 0) << k;  // starts at the lip edge
    EXPECT_NEAR(open(lip, 2) - p(kFaceMeshVertexCount + n + k, 2), 0.11 * iod, 1e-9) << k;  // ~10 mm back
  }
}

// Seen from the front through the parted lips, every cavity triangle faces the camera side
// (+Z) or the tube's axis, so a renderer that culls back faces still draws it.
TEST(MouthCavity, TrianglesFaceOutThroughTheMouth) {
  const MouthCavity cavity;
  const ExpressionField field(astronaut().positions());
  AvatarMesh m = cavity.addTo(astronaut());
  const Positions p = cavity.appendTo(field.deformed({{"jaw_open", 1}}));
  m.setPositions(p);
  Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();
  for (int i : cavity.lipLoop()) centre += p.row(i) / double(cavity.lipLoop().size());
  int faces = 0;
  for (const auto fh : m.mesh.faces()) {
    int v[3], k = 0;
    for (const auto vh : m.mesh.fv_range(fh)) v[k++] = vh.idx();
    if (v[0] < kFaceMeshVertexCount) continue;
    ++faces;
    const Eigen::RowVector3d a = p.row(v[0]), nrm = (p.row(v[1]) - a).cross(p.row(v[2]) - a);
    const Eigen::RowVector3d mid = (p.row(v[0]) + p.row(v[1]) + p.row(v[2])) / 3;
    Eigen::RowVector3d toAxis = centre - mid;
    toAxis.z() = 0;
    EXPECT_GT(nrm.z() + nrm.dot(toAxis.normalized()), 0) << "face " << fh.idx();
  }
  EXPECT_EQ(faces, 60);
}

TEST(MouthCavity, SamplesADarkSpotOfTheFacesTexture) {
  const AvatarMesh m = MouthCavity().addTo(astronaut());
  const cv::Mat tex = cv::imread(astronaut().texturePath.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(tex.empty());
  for (int i = kFaceMeshVertexCount; i < m.vertexCount(); ++i) {
    const auto uv = m.mesh.texcoord2D(TriMesh::VertexHandle(i));
    const int x = std::clamp(int(uv[0] * tex.cols), 0, tex.cols - 1);
    const int y = std::clamp(int((1 - uv[1]) * tex.rows), 0, tex.rows - 1);
    EXPECT_LT(tex.at<uchar>(y, x), 40) << i;
  }
}

// The second renderer draws the cavity from the same mesh data: the parted mouth is dark,
// where without the cavity it shows the background.
TEST(MouthCavity, SoftwareRendererShowsItDark) {
  const MouthCavity cavity;
  const ExpressionField field(astronaut().positions());
  RasterSyntheticRenderer plain(astronaut()), withCavity(cavity.addTo(astronaut()));
  SceneOptions scene;
  scene.background = cv::Mat(scene.camera.height, scene.camera.width, CV_8UC3, cv::Scalar(40, 200, 40));
  const Positions open = field.deformed({{"jaw_open", 1}});
  const Positions openWithCavity = cavity.appendTo(open);
  const HeadPose pose = plain.head().frontalPose(scene.camera);
  // Pixels well inside the projected inner-lip loop.
  const ImagePoints uv = plain.head().projectVertices(&open, pose, scene.camera);
  std::vector<cv::Point> poly;
  for (int i : cavity.lipLoop()) poly.emplace_back(cvRound(uv(i, 0)), cvRound(uv(i, 1)));
  cv::Mat inside(scene.camera.height, scene.camera.width, CV_8U, cv::Scalar(0));
  cv::fillPoly(inside, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(255));
  cv::erode(inside, inside, cv::Mat(), cv::Point(-1, -1), 2);
  ASSERT_GT(cv::countNonZero(inside), 200);
  const cv::Scalar before = cv::mean(plain.render(&open, pose, scene), inside);
  const cv::Scalar after = cv::mean(withCavity.render(&openWithCavity, pose, scene), inside);
  EXPECT_GT(before[1], 150);  // the green background through the hole
  EXPECT_LT(after[0] + after[1] + after[2], 3 * 40.0);
}

}  // namespace
}  // namespace fc
