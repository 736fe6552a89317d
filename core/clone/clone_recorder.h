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
  // The CSV is streamed to "<csvPath>.partial" and only renamed to csvPath by finish(), so
  // an interrupted run never leaves a csvPath that looks complete.
  CloneRecorder(std::filesystem::path jsonPath, const std::filesystem::path& csvPath, nlohmann::json header);
  void add(const ClonedFrame& f);
  // Writes the JSON (atomically: temporary file, then rename) and closes and renames the CSV.
  void finish(const nlohmann::json& summary);
  std::filesystem::path partialCsvPath() const;
  static nlohmann::json frameJson(const ClonedFrame& f);

 private:
  std::filesystem::path jsonPath_, csvPath_;
  nlohmann::json doc_;
  std::ofstream csv_;
};

}  // namespace fc
