// Atomic whole-file writes and the clean-up of their leftovers before a `clone --resume`:
// only the temporaries a clone run writes are removed, never the user's own files in --out.
#include "core/clone/atomic_write.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace fc {
namespace {

namespace fs = std::filesystem;

void touch(const fs::path& p) { std::ofstream(p) << "x"; }

std::string contents(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicWrite, ReplacesTheFileAndLeavesNoTemporary) {
  const fs::path dir = fs::path(::testing::TempDir()) / "fc_atomic_write";
  fs::remove_all(dir);
  fs::create_directories(dir);
  writeFileAtomically(dir / "anim.json", "first");
  writeFileAtomically(dir / "anim.json", "second");
  EXPECT_EQ(contents(dir / "anim.json"), "second");
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
}

TEST(AtomicWrite, StaleTemporariesOfACloneRunGoAndNothingElse) {
  const fs::path dir = fs::path(::testing::TempDir()) / "fc_atomic_stale";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* n : {".tmp-123-frame_00004.obj", ".tmp-9-anim.json", ".tmp-42-progress.json"}) touch(dir / n);
  // The user's files, some of them named like temporaries of other programs.
  for (const char* n : {"notes.tmp", ".tmp-draft.txt", ".tmp-12-holiday.mp4", "frame_00004.obj", ".tmp--frame_1.obj"})
    touch(dir / n);
  EXPECT_EQ(removeStaleTemporaries(dir), 3);
  for (const char* n : {"notes.tmp", ".tmp-draft.txt", ".tmp-12-holiday.mp4", "frame_00004.obj", ".tmp--frame_1.obj"})
    EXPECT_TRUE(fs::exists(dir / n)) << n;
  EXPECT_FALSE(fs::exists(dir / ".tmp-123-frame_00004.obj"));
}

}  // namespace
}  // namespace fc
