// The clone run's manifest (progress.json, what `facecloner clone --resume` trusts): a written
// manifest reads back unchanged, and every file of fuzz_clone_progress's corpus either reads
// (seeds, and merged inputs that happen to be manifests) or is refused with
// std::runtime_error — never another exception (a "version" that was a string threw
// nlohmann's type_error past every caller; regression-* files).
#include "core/clone/clone_progress.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

namespace fc {
namespace {

namespace fs = std::filesystem;

TEST(CloneProgress, AWrittenManifestReadsBack) {
  const fs::path file = fs::temp_directory_path() / ("fc_progress_" + std::to_string(::getpid()) + ".json");
  CloneProgress p;
  p.options = {{"source", "movie.avi"}, {"gain", 1.5}};
  p.inputs = {{"source", {{"size", 10}}}};
  p.completeFrames = 7;
  p.lastIndex = 9;
  p.error = "cut";
  writeCloneProgress(file, p);
  const auto back = readCloneProgress(file);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->options, p.options);
  EXPECT_EQ(back->inputs, p.inputs);
  EXPECT_EQ(back->completeFrames, 7);
  EXPECT_EQ(back->lastIndex, 9);
  EXPECT_EQ(back->error, "cut");
  fs::remove(file);
}

TEST(CloneProgress, CorpusFilesReadOrAreRefusedWithARuntimeError) {
  int seeds = 0, regressions = 0;
  for (const auto& e : fs::directory_iterator(FC_PROGRESS_CORPUS_DIR)) {
    const std::string name = e.path().filename().string();
    const bool regression = name.rfind("regression-", 0) == 0;
    const bool explored = name.size() == 40 && name.find_first_not_of("0123456789abcdef") == std::string::npos;
    try {
      const auto p = readCloneProgress(e.path());
      EXPECT_TRUE(p.has_value()) << name;
      EXPECT_FALSE(regression) << name << " must be refused";
      seeds += !explored;
    } catch (const std::runtime_error& ex) {
      EXPECT_TRUE(regression || explored) << name << " refused: " << ex.what();
      regressions += regression;
    }
  }
  EXPECT_GE(seeds, 2);
  EXPECT_GE(regressions, 2);
}

}  // namespace
}  // namespace fc
