#include "core/synth/poses_csv.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <sstream>

namespace fc {
namespace {

std::vector<HeadPose> randomPoses(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-50, 50), shift(-100, 100);
  std::vector<HeadPose> poses;
  for (int i = 0; i < n; ++i)
    poses.push_back(HeadPose::fromEuler({angle(rng), angle(rng) * 0.6, angle(rng) * 0.6},
                                        Eigen::Vector3d(shift(rng), shift(rng), 500 + shift(rng))));
  return poses;
}

TEST(PosesCsv, WritesTheTrackFormatHeader) {
  std::stringstream s;
  writePosesCsv(s, relativePoseRecords(randomPoses(2, 1)));
  std::string header;
  std::getline(s, header);
  EXPECT_EQ(header, "frame,qw,qx,qy,qz,tx,ty,tz,yaw_deg,pitch_deg,roll_deg,status");
}

TEST(PosesCsv, RoundTripsPosesAndStatus) {
  std::vector<PoseRecord> records = relativePoseRecords(randomPoses(50, 7));
  records[10].status = "lost";
  records[11].status = "recovered";
  std::stringstream s;
  writePosesCsv(s, records);
  const std::vector<PoseRecord> back = readPosesCsv(s);
  ASSERT_EQ(back.size(), records.size());
  for (size_t i = 0; i < records.size(); ++i) {
    EXPECT_EQ(back[i].frame, records[i].frame);
    EXPECT_LT(rotationErrorDeg(back[i].pose, records[i].pose), 1e-5);
    EXPECT_LT((back[i].pose.translation - records[i].pose.translation).norm(), 1e-3);
    EXPECT_EQ(back[i].status, records[i].status);
  }
}

TEST(PosesCsv, EulerColumnsAgreeWithTheQuaternion) {
  const std::vector<PoseRecord> records = relativePoseRecords({HeadPose{}, HeadPose::fromEuler({30, -12, 8})});
  std::stringstream s;
  writePosesCsv(s, records);
  std::string line;
  std::getline(s, line);
  std::getline(s, line);
  std::getline(s, line);
  EXPECT_NE(line.find(",30.0000,-12.0000,8.0000,tracked"), std::string::npos) << line;
}

TEST(PosesCsv, RotationIsRelativeToTheFirstFrameTranslationIsAbsolute) {
  const HeadPose first = HeadPose::fromEuler({10, 0, 0}, Eigen::Vector3d(1, 2, 400));
  const HeadPose later = HeadPose::fromEuler({10, 20, 0}, Eigen::Vector3d(5, 6, 450));
  const auto records = relativePoseRecords({first, later});
  EXPECT_LT(rotationErrorDeg(records[0].pose, HeadPose{}), 1e-9);
  HeadPose expect;
  expect.rotation = later.rotation * first.rotation.conjugate();
  EXPECT_LT(rotationErrorDeg(records[1].pose, expect), 1e-9);
  EXPECT_EQ(records[1].pose.translation, later.translation);
}

TEST(PosesCsv, FileRoundTripAndMalformedInput) {
  const auto path = std::filesystem::temp_directory_path() / "fc_poses_csv_test.csv";
  const auto records = relativePoseRecords(randomPoses(5, 3));
  writePosesCsv(path, records);
  EXPECT_EQ(readPosesCsv(path).size(), 5u);
  std::filesystem::remove(path);
  std::istringstream badHeader("frame,qw\n");
  EXPECT_THROW(readPosesCsv(badHeader), std::runtime_error);
  std::istringstream shortRow("frame,qw,qx,qy,qz,tx,ty,tz,yaw_deg,pitch_deg,roll_deg,status\n0,1,0,0\n");
  EXPECT_THROW(readPosesCsv(shortRow), std::runtime_error);
  std::istringstream badStatus(
      "frame,qw,qx,qy,qz,tx,ty,tz,yaw_deg,pitch_deg,roll_deg,status\n0,1,0,0,0,0,0,500,0,0,0,fine\n");
  EXPECT_THROW(readPosesCsv(badStatus), std::runtime_error);
}

}  // namespace
}  // namespace fc
