#include "core/synth/poses_csv.h"

#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace fc {
namespace {
const char* kHeader = "frame,qw,qx,qy,qz,tx,ty,tz,yaw_deg,pitch_deg,roll_deg,status";
}

std::vector<PoseRecord> relativePoseRecords(const std::vector<HeadPose>& poses) {
  std::vector<PoseRecord> out;
  out.reserve(poses.size());
  if (poses.empty()) return out;
  const Eigen::Quaterniond first = poses.front().rotation;
  for (size_t i = 0; i < poses.size(); ++i) {
    PoseRecord r;
    r.frame = static_cast<int>(i);
    // Relative to the first frame, in the camera frame: R_rel = R_i · R_0ᵀ.
    r.pose.rotation = (poses[i].rotation * first.conjugate()).normalized();
    r.pose.translation = poses[i].translation;
    out.push_back(r);
  }
  return out;
}

void writePosesCsv(std::ostream& out, const std::vector<PoseRecord>& records) {
  out << kHeader << '\n';
  for (const PoseRecord& r : records) {
    Eigen::Quaterniond q = r.pose.rotation.normalized();
    if (q.w() < 0) q.coeffs() = -q.coeffs();  // one sign per rotation, so files diff cleanly
    const EulerDeg e = r.pose.euler();
    out << r.frame << std::fixed << std::setprecision(9) << ',' << q.w() << ',' << q.x() << ',' << q.y() << ','
        << q.z() << std::setprecision(4) << ',' << r.pose.translation.x() << ',' << r.pose.translation.y() << ','
        << r.pose.translation.z() << ',' << e.yaw << ',' << e.pitch << ',' << e.roll << ',' << r.status << '\n';
    out.unsetf(std::ios::floatfield);
  }
}

void writePosesCsv(const std::filesystem::path& file, const std::vector<PoseRecord>& records) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  writePosesCsv(out, records);
  if (!out) throw std::runtime_error("error writing " + file.string());
}

std::vector<PoseRecord> readPosesCsv(std::istream& in) {
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("poses.csv: empty");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kHeader) throw std::runtime_error("poses.csv:1: unexpected header '" + line + "'");
  std::vector<PoseRecord> out;
  int lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (cells.size() != 12) throw std::runtime_error("poses.csv:" + std::to_string(lineNo) + ": expected 12 fields");
    try {
      PoseRecord r;
      r.frame = std::stoi(cells[0]);
      r.pose.rotation = Eigen::Quaterniond(std::stod(cells[1]), std::stod(cells[2]), std::stod(cells[3]),
                                           std::stod(cells[4]))
                            .normalized();
      r.pose.translation = {std::stod(cells[5]), std::stod(cells[6]), std::stod(cells[7])};
      // The Euler columns are derived for people; the quaternion is the truth, so they are not read back.
      r.status = cells[11];
      if (r.status != "tracked" && r.status != "lost" && r.status != "recovered")
        throw std::invalid_argument("status");
      out.push_back(r);
    } catch (const std::exception&) {
      throw std::runtime_error("poses.csv:" + std::to_string(lineNo) + ": malformed row");
    }
  }
  return out;
}

std::vector<PoseRecord> readPosesCsv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  return readPosesCsv(in);
}

}  // namespace fc
