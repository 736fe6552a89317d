#pragma once
// Writes a synthetic sequence to a folder:
//   frames/frame_00000.png ...  lossless frames (the tracker's exact input)
//   video.avi                   the same frames as Motion-JPEG (OpenCV's built-in encoder:
//                               no external codec needed), for players and `facecloner track`
//   poses.csv                   true poses, in the `facecloner track` format (core/synth/poses_csv.h)
//   scene.csv                   frame,light,light_azimuth_deg,occluder_target,occluded_fraction
//   features.csv                frame,<name>_x,<name>_y,<name>_visible,... true feature-point
//                               pixels and self-occlusion (only when the frames carry features,
//                               see ScriptedScene::setFeatures)
//   sequence.json               camera intrinsics, head frame, script name, seed, frame count

#include "core/synth/scripted_scene.h"

#include <opencv2/videoio.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace fc {

struct SequenceWriterOptions {
  bool pngFrames = true;
  bool video = true;
  double fps = 30.0;
};

class SequenceWriter {
 public:
  // Creates dir (and dir/frames). Throws std::runtime_error if it cannot.
  SequenceWriter(std::filesystem::path dir, const PinholeCamera& camera, SequenceWriterOptions options = {});
  ~SequenceWriter();

  // Column names for features.csv (the frames' features rows, in this order).
  void setFeatureNames(std::vector<std::string> names) { featureNames_ = std::move(names); }
  void add(const SynthFrame& frame);
  // Writes the tables; metadata is merged into sequence.json (avatar, motion, seed ...).
  void finish(const HeadFrame& headFrame, const std::string& motionName, std::uint64_t seed,
              const std::string& avatarPath);

  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  PinholeCamera camera_;
  SequenceWriterOptions options_;
  cv::VideoWriter video_;             // opened on the first frame
  std::vector<HeadPose> poses_;
  std::vector<SynthFrame> scene_;     // images dropped, channels kept
  std::vector<std::string> featureNames_;
};

}  // namespace fc
