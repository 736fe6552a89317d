// libFuzzer target: arbitrary bytes as a `facecloner clone` progress manifest (progress.json,
// what `--resume` trusts), through fc::readCloneProgress. Contract: the reader either throws
// std::runtime_error (which the CLI reports) or returns a manifest with a frame count ≥ 0;
// any other exception (nlohmann's type errors, say) escapes and is a finding.
#include "core/clone/clone_progress.h"
#include "tests/fuzz/fuzz_input_file.h"

#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = fc::fuzz::writeInput(data, size, ".json");
  try {
    const auto p = fc::readCloneProgress(path);
    if (!p) fc::fuzz::violated("readCloneProgress", "an existing file read as no manifest");
    if (p->completeFrames < 0) fc::fuzz::violated("readCloneProgress", "negative frame count accepted");
  } catch (const std::runtime_error&) {
    // The one acceptable refusal.
  }
  return 0;
}
