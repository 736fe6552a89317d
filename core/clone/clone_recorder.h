#pragma once
// Writes a cloned sequence for other tools: per frame the head pose and δv per feature point
// (JSON: one document; CSV: one row per frame), the stream a VMC/Live Link sender or a
// spreadsheet can take as is. Units: pose in core/pose conventions (head → camera, mm,
// quaternion w x y z, Euler degrees for people), δv in inter-ocular distances, head frame
// (x right, y down, z away from the camera).

#include "core/clone/clone_pipeline.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace fc {

class CloneRecorder {
 public:
  // csvPath may be empty (no CSV). Throws std::runtime_error if the CSV cannot be opened.
  CloneRecorder(std::filesystem::path jsonPath, const std::filesystem::path& csvPath, nlohmann::json header);
  void add(const ClonedFrame& f);
  // Writes the JSON (atomically: temporary file, then rename) and closes the CSV.
  void finish(const nlohmann::json& summary);
  static nlohmann::json frameJson(const ClonedFrame& f);

 private:
  std::filesystem::path jsonPath_;
  nlohmann::json doc_;
  std::ofstream csv_;
};

}  // namespace fc
