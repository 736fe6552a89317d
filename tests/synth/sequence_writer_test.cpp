// The writer without a renderer: frames are plain generated images with known poses.
#include "core/synth/sequence_writer.h"

#include "core/synth/cluttered_background.h"
#include "core/synth/poses_csv.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <fstream>

namespace fc {
namespace {

TEST(SequenceWriter, WritesFramesVideoPosesSceneAndMetadata) {
  const auto dir = std::filesystem::temp_directory_path() / "fc_sequence_writer_test";
  std::filesystem::remove_all(dir);
  const PinholeCamera camera = PinholeCamera::forImage(160, 120);
  const MotionScript script = MotionScript::builtin("yaw").resampled(6);
  const HeadPose start = HeadPose::fromEuler({}, Eigen::Vector3d(0, 0, 450));
  {
    SequenceWriter writer(dir, camera);
    writer.setFeatureNames({"nose", "chin"});
    for (int i = 0; i < script.frameCount(); ++i) {
      SynthFrame f;
      f.features.resize(2, 2);
      f.features << 10 + i, 20, 30, 40.5;
      f.featureVisible = {true, i % 2 == 0};
      f.index = i;
      f.image = clutteredBackground({160, 120}, 100 + i);
      f.pose = script.pose(i, start);
      f.channels = script.at(i);
      writer.add(f);
    }
    EXPECT_THROW(writer.add(SynthFrame{}), std::invalid_argument);
    SynthFrame noFeatures;
    noFeatures.image = clutteredBackground({160, 120}, 1);
    EXPECT_THROW(writer.add(noFeatures), std::invalid_argument) << "feature count must match the names";
    writer.finish(HeadFrame{}, script.name(), 9, "avatar.obj");
  }
  // PNG frames are lossless.
  const cv::Mat f3 = cv::imread((dir / "frames" / "frame_00003.png").string());
  EXPECT_EQ(cv::norm(f3, clutteredBackground({160, 120}, 103), cv::NORM_INF), 0.0);
  EXPECT_FALSE(std::filesystem::exists(dir / "frames" / "frame_00006.png"));
  // The video opens and holds every frame.
  cv::VideoCapture video((dir / "video.avi").string());
  ASSERT_TRUE(video.isOpened());
  int n = 0;
  cv::Mat frame;
  while (video.read(frame)) {
    EXPECT_EQ(frame.size(), cv::Size(160, 120));
    ++n;
  }
  EXPECT_EQ(n, 6);
  // poses.csv carries the script's truth.
  const auto records = readPosesCsv(dir / "poses.csv");
  ASSERT_EQ(records.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_LT(rotationErrorDeg(records[i].pose, script.pose(i, start)), 1e-5);
  EXPECT_NEAR(records[0].pose.translation.z(), 450, 1e-3);
  // sequence.json has the camera.
  std::ifstream js(dir / "sequence.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_EQ(j["camera"]["width"], 160);
  EXPECT_EQ(j["camera"]["fx"], 160.0);
  EXPECT_EQ(j["frames"], 6);
  EXPECT_EQ(j["motion"], "yaw");
  std::ifstream scene(dir / "scene.csv");
  std::string header;
  std::getline(scene, header);
  EXPECT_EQ(header, "frame,light,light_azimuth_deg,occluder_target,occluded_fraction");
  std::ifstream features(dir / "features.csv");
  std::string line;
  std::getline(features, line);
  EXPECT_EQ(line, "frame,nose_x,nose_y,nose_visible,chin_x,chin_y,chin_visible");
  std::getline(features, line);
  std::getline(features, line);
  EXPECT_EQ(line, "1,11.000,20.000,1,30.000,40.500,0");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fc
