#pragma once
// poses.csv, the per-frame head-pose table shared by `facecloner synth` (ground truth) and
// `facecloner track` (estimates), so one reader compares them. Header:
//   frame,qw,qx,qy,qz,tx,ty,tz,yaw_deg,pitch_deg,roll_deg,status
// q: the head's rotation relative to the first frame, unit quaternion, OpenCV camera frame
//    (x right, y down, z forward); t: the head centre in the camera frame, millimetres;
// Euler angles: HeadPose::euler() of that rotation (for people; the quaternion is the truth);
// status: tracked | lost | recovered (ground truth is always "tracked").

#include "core/pose/head_pose.h"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace fc {

struct PoseRecord {
  int frame = 0;
  HeadPose pose;  // rotation relative to the first frame, translation absolute (camera frame)
  std::string status = "tracked";
};

// Turns absolute head→camera poses into records (rotation relative to poses[0]).
std::vector<PoseRecord> relativePoseRecords(const std::vector<HeadPose>& absolutePoses);

void writePosesCsv(std::ostream& out, const std::vector<PoseRecord>& records);
void writePosesCsv(const std::filesystem::path& file, const std::vector<PoseRecord>& records);
// Throws std::runtime_error naming the line on a malformed row or header.
std::vector<PoseRecord> readPosesCsv(std::istream& in);
std::vector<PoseRecord> readPosesCsv(const std::filesystem::path& file);

}  // namespace fc
