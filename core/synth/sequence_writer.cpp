#include "core/synth/sequence_writer.h"

#include "core/synth/poses_csv.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace fc {

SequenceWriter::SequenceWriter(std::filesystem::path dir, const PinholeCamera& camera, SequenceWriterOptions options)
    : dir_(std::move(dir)), camera_(camera), options_(options) {
  std::error_code ec;
  std::filesystem::create_directories(dir_ / "frames", ec);
  if (ec) throw std::runtime_error("cannot create " + (dir_ / "frames").string() + ": " + ec.message());
}

SequenceWriter::~SequenceWriter() = default;

void SequenceWriter::add(const SynthFrame& frame) {
  if (frame.image.cols != camera_.width || frame.image.rows != camera_.height || frame.image.type() != CV_8UC3)
    throw std::invalid_argument("SequenceWriter: frame is not a camera-sized BGR image");
  if (frame.features.rows() != Eigen::Index(featureNames_.size()) ||
      frame.featureVisible.size() != featureNames_.size())
    throw std::invalid_argument("SequenceWriter: frame has " + std::to_string(frame.features.rows()) +
                                " feature points, setFeatureNames gave " + std::to_string(featureNames_.size()));
  if (options_.pngFrames) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", static_cast<int>(poses_.size()));
    const auto path = dir_ / "frames" / name;
    if (!cv::imwrite(path.string(), frame.image)) throw std::runtime_error("cannot write " + path.string());
  }
  if (options_.video) {
    if (!video_.isOpened()) {
      const auto path = dir_ / "video.avi";
      // CAP_OPENCV_MJPEG: OpenCV's own AVI/MJPEG writer, present in every build (no FFmpeg).
      video_.open(path.string(), cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), options_.fps,
                  cv::Size(camera_.width, camera_.height));
      if (!video_.isOpened()) throw std::runtime_error("cannot open video writer for " + path.string());
    }
    video_.write(frame.image);
  }
  poses_.push_back(frame.pose);
  SynthFrame kept = frame;
  kept.image = cv::Mat();
  scene_.push_back(kept);
}

void SequenceWriter::finish(const HeadFrame& head, const std::string& motionName, std::uint64_t seed,
                            const std::string& avatarPath) {
  if (video_.isOpened()) video_.release();
  writePosesCsv(dir_ / "poses.csv", relativePoseRecords(poses_));
  {
    std::ofstream out(dir_ / "scene.csv");
    out << "frame,light,light_azimuth_deg,occluder_target,occluded_fraction\n";
    for (const SynthFrame& f : scene_)
      out << f.index << ',' << f.channels.light << ',' << f.channels.lightAzimuth << ',' << f.channels.occluder << ','
          << f.occludedFraction << '\n';
    if (!out) throw std::runtime_error("cannot write scene.csv in " + dir_.string());
  }
  if (!featureNames_.empty()) {
    std::ofstream out(dir_ / "features.csv");
    out << "frame";
    for (const std::string& n : featureNames_) out << ',' << n << "_x," << n << "_y," << n << "_visible";
    out << '\n' << std::fixed << std::setprecision(3);
    for (const SynthFrame& f : scene_) {
      out << f.index;
      for (Eigen::Index i = 0; i < f.features.rows(); ++i)
        out << ',' << f.features(i, 0) << ',' << f.features(i, 1) << ',' << (f.featureVisible[size_t(i)] ? 1 : 0);
      out << '\n';
    }
    if (!out) throw std::runtime_error("cannot write features.csv in " + dir_.string());
  }
  nlohmann::json j;
  j["frames"] = poses_.size();
  j["fps"] = options_.fps;
  j["camera"] = {{"width", camera_.width}, {"height", camera_.height}, {"fx", camera_.fx},
                 {"fy", camera_.fy},       {"cx", camera_.cx},         {"cy", camera_.cy}};
  j["head_frame"] = {{"mesh_centre", {head.meshCentre.x(), head.meshCentre.y(), head.meshCentre.z()}},
                     {"mm_per_unit", head.mmPerUnit},
                     {"rule", "X_head = mm_per_unit * diag(1,-1,-1) * (X_mesh - mesh_centre)"}};
  if (!poses_.empty()) {
    const HeadPose& p = poses_.front();
    j["first_pose"] = {{"q_wxyz", {p.rotation.w(), p.rotation.x(), p.rotation.y(), p.rotation.z()}},
                       {"t_mm", {p.translation.x(), p.translation.y(), p.translation.z()}}};
  }
  j["motion"] = motionName;
  j["seed"] = seed;
  j["avatar"] = avatarPath;
  j["files"] = {{"frames", options_.pngFrames ? "frames/frame_%05d.png" : ""},
                {"video", options_.video ? "video.avi" : ""},
                {"poses", "poses.csv"},
                {"scene", "scene.csv"},
                {"features", featureNames_.empty() ? "" : "features.csv"}};
  std::ofstream out(dir_ / "sequence.json");
  out << j.dump(2) << '\n';
  if (!out) throw std::runtime_error("cannot write sequence.json in " + dir_.string());
}

}  // namespace fc
