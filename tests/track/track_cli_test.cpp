// `facecloner track` end to end: an image sequence in, poses.csv out (header and one row per
// frame as the issue specifies), accuracy printed against a truth file; bad usage exits 2.
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/track/synthetic_face_sequence.h"

#include "tests/support/run_cli.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

namespace fc {
namespace {

namespace fs = std::filesystem;

int run(const std::string& args, std::string* output = nullptr) {
  const test::CliRun r = test::runCli(FC_FACECLONER_EXE, args);
  if (output) *output = r.output;
  return r.code;
}

TEST(TrackCli, WritesOnePoseRowPerFrameAndReportsAccuracy) {
  const fs::path dir = fs::temp_directory_path() / "fc_track_cli_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const PinholeCamera cam = PinholeCamera::forImage(320, 240);
  const ProjectedFace face = makeProjectedFace(loadAvatarMesh(builtinAvatarPath()));
  const SyntheticCase c = makeSyntheticCase("roll", face, cam, 12);
  const cv::Mat bg = trackingTestBackground(cv::Size(320, 240));
  std::ofstream truth(dir / "truth.csv");
  truth << "frame,qw,qx,qy,qz,tx,ty,tz,yaw_deg,pitch_deg,roll_deg,status\n";
  for (int k = 0; k < 12; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "f_%03d.png", k);
    ASSERT_TRUE(cv::imwrite((dir / name).string(), renderSyntheticFrame(c, k, face, cam, bg)));
    const HeadPose& p = c.truth[k];
    const EulerDeg e = p.euler();
    truth << k << "," << p.rotation.w() << "," << p.rotation.x() << "," << p.rotation.y() << "," << p.rotation.z()
          << "," << p.translation.x() << "," << p.translation.y() << "," << p.translation.z() << "," << e.yaw << ","
          << e.pitch << "," << e.roll << ",tracked\n";
  }
  truth.close();
  // A scene.csv (as `facecloner synth` writes it) whose occluder covers frames 3–5: there is no
  // hand in these frames, so the pose is never off and it "recovers" at once.
  std::ofstream scene(dir / "scene.csv");
  scene << "frame,light,light_azimuth_deg,occluder_target,occluded_fraction\n";
  for (int k = 0; k < 12; ++k) scene << k << ",1,-25," << (k >= 3 && k <= 5 ? "0.3,0.3" : "0,0") << "\n";
  scene.close();
  const cv::Rect box = faceBoxAt(face, c.truth[0], cam);
  const std::string boxArg = std::to_string(box.x) + "," + std::to_string(box.y) + "," + std::to_string(box.width) +
                             "," + std::to_string(box.height);
  std::string out;
  ASSERT_EQ(run("track " + (dir / "f_%03d.png").string() + " --out " + (dir / "poses.csv").string() + " --box " + boxArg +
                    " --face-width 135 --truth " + (dir / "truth.csv").string() + " --scene " + (dir / "scene.csv").string(),
                &out),
            0)
      << out;
  std::ifstream csv(dir / "poses.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "frame,qw,qx,qy,qz,tx,ty,tz,yaw_deg,pitch_deg,roll_deg,status");
  int rows = 0;
  while (std::getline(csv, line))
    if (!line.empty()) ++rows;
  EXPECT_EQ(rows, 12);
  EXPECT_NE(out.find("error (mean/max)"), std::string::npos) << out;
  EXPECT_NE(out.find("frames to recover after the occluder: 0"), std::string::npos) << out;
  fs::remove_all(dir);
}

// A folder of images is read in name order; an AVI through core's FFmpeg reader, and one cut
// short ends with exit status 1, a message that says so, and the poses of the frames before
// the damage written (issue 26: the command used OpenCV's backend, which a damaged file could hang).
TEST(TrackCli, ReadsAFolderAndKeepsThePosesOfATruncatedVideo) {
  const fs::path dir = fs::temp_directory_path() / ("fc_track_cli_video_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "frames");
  const PinholeCamera cam = PinholeCamera::forImage(320, 240);
  const ProjectedFace face = makeProjectedFace(loadAvatarMesh(builtinAvatarPath()));
  const SyntheticCase c = makeSyntheticCase("yaw", face, cam, 30);
  const cv::Mat bg = trackingTestBackground(cv::Size(320, 240));
  cv::VideoWriter avi((dir / "clip.avi").string(), cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30,
                      cv::Size(320, 240));
  ASSERT_TRUE(avi.isOpened());
  for (int k = 0; k < 30; ++k) {
    const cv::Mat f = renderSyntheticFrame(c, k, face, cam, bg);
    avi.write(f);
    if (k < 10) {
      char name[64];
      std::snprintf(name, sizeof name, "img_%02d.png", k);
      ASSERT_TRUE(cv::imwrite((dir / "frames" / name).string(), f));
    }
  }
  avi.release();
  const auto rows = [](const fs::path& csv) {
    std::ifstream in(csv);
    std::string line;
    int n = -1;  // the header
    while (std::getline(in, line))
      if (!line.empty()) ++n;
    return n;
  };
  const cv::Rect box = faceBoxAt(face, c.truth[0], cam);
  const std::string boxArg = " --box " + std::to_string(box.x) + "," + std::to_string(box.y) + "," +
                             std::to_string(box.width) + "," + std::to_string(box.height);
  std::string out;
  ASSERT_EQ(run("track " + (dir / "frames").string() + " --out " + (dir / "folder.csv").string() + boxArg, &out), 0) << out;
  EXPECT_EQ(rows(dir / "folder.csv"), 10);
  ASSERT_EQ(run("track " + (dir / "clip.avi").string() + " --out " + (dir / "whole.csv").string() + boxArg, &out), 0) << out;
  EXPECT_EQ(rows(dir / "whole.csv"), 30);
  // The same clip cut at 60 % of its bytes: the header still announces 30 frames.
  {
    std::ifstream in(dir / "clip.avi", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir / "cut.avi", std::ios::binary) << bytes.substr(0, bytes.size() * 6 / 10);
  }
  EXPECT_EQ(run("track " + (dir / "cut.avi").string() + " --out " + (dir / "cut.csv").string() + boxArg, &out), 1) << out;
  EXPECT_NE(out.find("ended early"), std::string::npos) << out;
  const int kept = rows(dir / "cut.csv");
  EXPECT_GT(kept, 5) << "the frames before the damage are kept";
  EXPECT_LT(kept, 30);
  fs::remove_all(dir);
}

// --help anywhere explains the command and does nothing else (it used to count only first).
TEST(TrackCli, HelpAfterOtherArgumentsPrintsUsageAndWritesNothing) {
  const auto out = std::filesystem::temp_directory_path() / ("fc_help_" + std::to_string(::getpid()) + ".csv");
  const test::CliRun r = test::runCli(FC_FACECLONER_EXE, "track missing.avi --out '" + out.string() + "' --help");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("usage: facecloner track"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(TrackCli, BadUsageExitsWithTwo) {
  EXPECT_EQ(run("track"), 2);
  EXPECT_EQ(run("track some.avi --out x.csv --method kalman"), 2);
  EXPECT_EQ(run("track some.avi --out x.csv --box 1,2,3"), 2);
  EXPECT_EQ(run("track some.avi --out x.csv --detector haar"), 2);
  EXPECT_EQ(run("track /nonexistent/video.avi --out x.csv"), 1);
}

}  // namespace
}  // namespace fc
