#pragma once
// The progress manifest of a `facecloner clone` run (DIR/progress.json): which options the
// run was started with and how many frames have all their outputs on disk. It is rewritten
// atomically after each frame's outputs, so "k frames complete" always means the first k
// frames' files exist whole; `--resume` reads it to carry on (docs/cloning.md).

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>

namespace fc {

struct CloneProgress {
  nlohmann::json options;    // what determines the output (source, rig, settings): a resume must match
  nlohmann::json inputs;     // fingerprints of the files the options name (input_fingerprint.h): these too
  long completeFrames = 0;   // frames written, in delivery order
  int lastIndex = -1;        // source index of the last frame written
  bool finished = false;     // the run ended and anim.json / anim.csv are in place
  std::string error;         // why it ended early, if it did (a truncated video, a camera that died)
};

void writeCloneProgress(const std::filesystem::path& file, const CloneProgress& p);
// Nothing if the file does not exist; std::runtime_error if it exists but is not a manifest.
std::optional<CloneProgress> readCloneProgress(const std::filesystem::path& file);

}  // namespace fc
