#include "core/clone/clone_recorder.h"

#include "core/clone/atomic_write.h"
#include "core/features/feature_points.h"

#include <cmath>
#include <stdexcept>

namespace fc {
namespace {

double finiteOr0(double v) { return std::isfinite(v) ? v : 0.0; }

}  // namespace

CloneRecorder::CloneRecorder(std::filesystem::path jsonPath, const std::filesystem::path& csvPath,
                             nlohmann::json header)
    : jsonPath_(std::move(jsonPath)), csvPath_(csvPath), doc_(std::move(header)) {
  auto& names = doc_["features"] = nlohmann::json::array();
  for (const auto& d : extendedFeaturePoints()) names.push_back(d.name);
  doc_["units"] = {{"translation", "mm, camera frame (x right, y down, z forward)"},
                   {"rotation", "quaternion w x y z, head -> camera"},
                   {"dv", "inter-ocular distances, head frame (x right, y down, z away from camera)"}};
  doc_["frames"] = nlohmann::json::array();
  if (!csvPath.empty()) {
    csv_.open(partialCsvPath());
    if (!csv_) throw std::runtime_error("cannot write " + partialCsvPath().string());
    csv_ << "frame,time,status,quality,qw,qx,qy,qz,tx,ty,tz,yaw,pitch,roll,latency_ms";
    for (const auto& d : extendedFeaturePoints()) csv_ << "," << d.name << "_x," << d.name << "_y," << d.name << "_z";
    csv_ << "\n";
  }
}

nlohmann::json CloneRecorder::frameJson(const ClonedFrame& f) {
  const auto& q = f.pose.rotation;
  const EulerDeg e = f.pose.euler();
  nlohmann::json dv = nlohmann::json::array(), conf = nlohmann::json::array();
  for (int r = 0; r < f.dv.rows(); ++r) dv.push_back({f.dv(r, 0), f.dv(r, 1), f.dv(r, 2)});
  for (float c : f.confidence) conf.push_back(c);
  // What drives the avatar, as the studio's takes keep it: `facecloner export` reads these.
  nlohmann::json disp = nlohmann::json::array(), transform = nlohmann::json::array();
  for (int r = 0; r < f.avatarDisplacements.rows(); ++r)
    disp.push_back({f.avatarDisplacements(r, 0), f.avatarDisplacements(r, 1), f.avatarDisplacements(r, 2)});
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) transform.push_back(f.avatarTransform.matrix()(r, c));
  return {{"index", f.index},
          {"time", f.timeSec},
          {"status", toString(f.status)},
          {"track_status", toString(f.trackStatus)},
          {"quality", f.quality},
          {"pose",
           {{"rotation", {q.w(), q.x(), q.y(), q.z()}},
            {"translation", {f.pose.translation.x(), f.pose.translation.y(), f.pose.translation.z()}},
            {"euler_deg", {{"yaw", e.yaw}, {"pitch", e.pitch}, {"roll", e.roll}}}}},
          {"dv", dv},
          {"confidence", conf},
          {"displacements", disp},
          {"avatar_transform", transform},
          {"timing_ms",
           {{"capture", f.timing.captureMs},
            {"pose", f.timing.poseMs},
            {"features", f.timing.featuresMs},
            {"parameters", f.timing.parametersMs},
            {"deformation", f.timing.deformMs},
            {"latency", f.timing.latencyMs}}}};
}

void CloneRecorder::add(const ClonedFrame& f) {
  doc_["frames"].push_back(frameJson(f));
  if (!csv_.is_open()) return;
  const auto& q = f.pose.rotation;
  const EulerDeg e = f.pose.euler();
  csv_ << f.index << "," << f.timeSec << "," << toString(f.status) << "," << f.quality << "," << q.w() << "," << q.x()
       << "," << q.y() << "," << q.z() << "," << f.pose.translation.x() << "," << f.pose.translation.y() << ","
       << f.pose.translation.z() << "," << e.yaw << "," << e.pitch << "," << e.roll << "," << f.timing.latencyMs;
  for (int r = 0; r < f.dv.rows(); ++r)
    csv_ << "," << finiteOr0(f.dv(r, 0)) << "," << finiteOr0(f.dv(r, 1)) << "," << finiteOr0(f.dv(r, 2));
  csv_ << "\n";
}

void CloneRecorder::finish(const nlohmann::json& summary) {
  doc_["summary"] = summary;
  writeFileAtomically(jsonPath_, doc_.dump(1) + "\n");
  if (csv_.is_open()) {
    csv_.close();
    if (!csv_) throw std::runtime_error("write failed (disk full?): " + partialCsvPath().string());
    commitFile(partialCsvPath(), csvPath_);  // synced and renamed like every other output
  }
}

std::filesystem::path CloneRecorder::partialCsvPath() const { return csvPath_.string() + ".partial"; }

}  // namespace fc
