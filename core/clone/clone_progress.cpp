#include "core/clone/clone_progress.h"

#include "core/clone/atomic_write.h"

#include <fstream>
#include <stdexcept>

namespace fc {

void writeCloneProgress(const std::filesystem::path& file, const CloneProgress& p) {
  const nlohmann::json j = {{"version", 1},
                            {"options", p.options},
                            {"inputs", p.inputs},
                            {"complete_frames", p.completeFrames},
                            {"last_index", p.lastIndex},
                            {"finished", p.finished},
                            {"error", p.error}};
  writeFileAtomically(file, j.dump(1) + "\n");
}

std::optional<CloneProgress> readCloneProgress(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return std::nullopt;
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  // "version" is looked at only when it is an integer: json::value() throws a type_error for
  // a string there, which escaped every caller (`clone --resume` died on a damaged manifest;
  // found by fuzz_clone_progress).
  const auto isVersion1 = [&j] {
    const auto v = j.find("version");
    return v != j.end() && v->is_number_integer() && v->get<long long>() == 1;
  };
  if (j.is_discarded() || !j.is_object() || !isVersion1() || !j.contains("complete_frames"))
    throw std::runtime_error(file.string() + " is not a clone progress file (version 1)");
  try {
    CloneProgress p;
    p.options = j.at("options");
    p.inputs = j.value("inputs", nlohmann::json());  // absent in manifests of earlier builds
    p.completeFrames = j.at("complete_frames").get<long>();
    p.lastIndex = j.at("last_index").get<int>();
    p.finished = j.at("finished").get<bool>();
    p.error = j.value("error", "");
    if (p.completeFrames < 0) throw std::runtime_error("negative frame count");
    return p;
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": damaged clone progress file (" + e.what() + ")");
  }
}

}  // namespace fc
