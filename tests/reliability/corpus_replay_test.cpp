// Every file of the fuzzers' corpora, replayed through the real loaders in the ordinary
// build. Seeds must load (they are valid by construction); every regression-* file is an
// input a fuzzer once crashed or hung on, and must now be refused with a typed error.
#include "core/rig/rig_error.h"
#include "core/rig/rig_io.h"
#include "tests/reliability/reliability_util.h"

#include <gtest/gtest.h>

namespace fc {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> corpus(const std::string& target) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(FC_FUZZ_CORPUS_DIR) / target)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

bool isRegression(const fs::path& p) { return p.filename().string().rfind("regression-", 0) == 0; }

// An input scripts/fuzz-campaign.sh merged in because it grew coverage, named by its SHA-1 as
// libFuzzer names it: neither valid nor a known problem, so it may load or be refused, but
// only with the reader's typed error (anything else escapes and fails the test).
bool isExplored(const fs::path& p) {
  const std::string n = p.filename().string();
  return n.size() == 40 && n.find_first_not_of("0123456789abcdef") == std::string::npos;
}

class MeshCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(MeshCorpus, SeedsLoadAndRegressionsAreRefused) {
  const auto files = corpus("fuzz_mesh_" + GetParam());
  ASSERT_GE(files.size(), 2u);
  for (const auto& f : files) {
    if (isRegression(f)) {
      EXPECT_TRUE(test::meshErrorOf(f).has_value()) << f.filename() << " must be refused";
      continue;
    }
    if (isExplored(f)) {
      // loadAvatarMesh under meshErrorOf: a MeshError is fine; the file name must be in it.
      (void)test::meshErrorOf(f);
      continue;
    }
    try {
      loadAvatarMesh(f);
    } catch (const MeshError& e) {
      ADD_FAILURE() << "seed refused: " << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, MeshCorpus, ::testing::Values("obj", "ply", "off", "stl", "om"));

TEST(RigCorpus, SeedsReadBackAndRegressionsAreRefused) {
  const auto files = corpus("fuzz_rig_json");
  ASSERT_GE(files.size(), 3u);
  for (const auto& f : files) {
    if (isRegression(f)) {
      EXPECT_THROW(readRig(f), RigError) << f.filename();
    } else if (isExplored(f)) {
      try {
        readRig(f);
      } catch (const RigError&) {
      }
    } else {
      EXPECT_NO_THROW(readRig(f)) << f.filename();
    }
  }
}

}  // namespace
}  // namespace fc
