#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/synth/expression_field.h"
#include "core/synth/mouth_cavity.h"
#include "ui/render/vtk_synthetic_renderer.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace fc {
namespace {

// Share of background-coloured pixels, and the mean grey, inside the projected inner-lip
// loop (eroded by 2 px, so the lips' own edge pixels do not count).
struct MouthPixels {
  double backgroundShare = 0, meanGrey = 0;
  int count = 0;
};

MouthPixels mouthPixels(const cv::Mat& image, const ImagePoints& uv, const std::vector<int>& loop, cv::Vec3b bg) {
  std::vector<cv::Point> poly;
  for (int i : loop) poly.emplace_back(cvRound(uv(i, 0)), cvRound(uv(i, 1)));
  cv::Mat inside(image.size(), CV_8U, cv::Scalar(0));
  cv::fillPoly(inside, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(255));
  cv::erode(inside, inside, cv::Mat(), cv::Point(-1, -1), 2);
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  MouthPixels m;
  int background = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      if (!inside.at<uchar>(y, x)) continue;
      ++m.count;
      m.meanGrey += grey.at<uchar>(y, x);
      if (cv::norm(image.at<cv::Vec3b>(y, x), bg, cv::NORM_L1) < 30) ++background;
    }
  if (m.count > 0) {
    m.meanGrey /= m.count;
    m.backgroundShare = double(background) / m.count;
  }
  return m;
}

// What the renderer shows through a parted mouth: without the cavity, the background (no
// camera would see that); with it, a dark interior, frontal and turned.
TEST(MouthCavityRender, OpenMouthShowsADarkInteriorNotTheBackground) {
  const AvatarMesh face = loadAvatarMesh(builtinAvatarPath("astronaut_face"));
  const MouthCavity cavity;
  const ExpressionField field(face.positions());
  VtkSyntheticRenderer plain(face), withCavity(cavity.addTo(face));
  SceneOptions scene;
  const cv::Vec3b bg(40, 200, 40);
  scene.background = cv::Mat(scene.camera.height, scene.camera.width, CV_8UC3, cv::Scalar(bg));
  const Positions open = field.deformed({{"jaw_open", 1}});
  const Positions openWithCavity = cavity.appendTo(open);
  for (double yawDeg : {0.0, 20.0}) {
    HeadPose pose = plain.head().frontalPose(scene.camera);
    pose.rotation = Eigen::AngleAxisd(yawDeg * M_PI / 180, Eigen::Vector3d::UnitY());
    const ImagePoints uv = plain.head().projectVertices(&open, pose, scene.camera);
    const MouthPixels before = mouthPixels(plain.render(&open, pose, scene), uv, cavity.lipLoop(), bg);
    const MouthPixels after = mouthPixels(withCavity.render(&openWithCavity, pose, scene), uv, cavity.lipLoop(), bg);
    ASSERT_GT(before.count, 200) << yawDeg;  // the open mouth covers a few hundred pixels
    EXPECT_GT(before.backgroundShare, 0.9) << yawDeg;  // today's hole
    EXPECT_EQ(after.backgroundShare, 0) << yawDeg;
    EXPECT_LT(after.meanGrey, 40) << yawDeg;
  }
}

}  // namespace
}  // namespace fc
