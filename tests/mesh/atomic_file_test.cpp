// The one atomic-write helper of core (core/mesh/atomic_file.h): the target ends up with the
// new bytes or keeps the old ones, no temporary is left either way, and failures name the path.
#include "core/mesh/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <unistd.h>

namespace fc {
namespace {

namespace fs = std::filesystem;

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int filesIn(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

fs::path freshDir(const char* name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(AtomicFile, ReplacesTheFileAndLeavesNoTemporary) {
  const fs::path dir = freshDir("fc_atomic_file");
  writeFileAtomically(dir / "a.json", "first");
  writeFileAtomically(dir / "a.json", std::string(1 << 20, 'x'));
  EXPECT_EQ(contents(dir / "a.json"), std::string(1 << 20, 'x'));
  EXPECT_EQ(filesIn(dir), 1);
}

TEST(AtomicFile, AWriterThatFailsLeavesTheOldFileAndNoTemporary) {
  const fs::path dir = freshDir("fc_atomic_file_fail");
  writeFileAtomically(dir / "mesh.obj", "old");
  fs::path seen;
  try {
    writeAtomically(dir / "mesh.obj", [&](const fs::path& tmp) {
      seen = tmp;
      std::ofstream(tmp) << "half";
      throw std::runtime_error("writer failed");
    });
    FAIL() << "no error";
  } catch (const AtomicWriteError& e) {
    EXPECT_EQ(e.path(), dir / "mesh.obj");
    EXPECT_NE(std::string(e.what()).find((dir / "mesh.obj").string()), std::string::npos) << e.what();
    EXPECT_EQ(e.reason(), "writer failed");
  }
  EXPECT_EQ(seen.parent_path(), dir) << "same folder: rename is atomic only within one filesystem";
  EXPECT_EQ(seen.extension(), ".obj") << "writers that pick a format by extension see it";
  EXPECT_EQ(contents(dir / "mesh.obj"), "old");
  EXPECT_EQ(filesIn(dir), 1);
}

TEST(AtomicFile, AMissingFolderIsNamed) {
  const fs::path target = fs::path(::testing::TempDir()) / "fc_atomic_no_such_dir" / "x.json";
  fs::remove_all(target.parent_path());
  try {
    writeFileAtomically(target, "x");
    FAIL() << "no error";
  } catch (const AtomicWriteError& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, AReadOnlyFolderKeepsTheOldFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
  const fs::path dir = freshDir("fc_atomic_ro");
  writeFileAtomically(dir / "a.json", "old");
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_THROW(writeFileAtomically(dir / "a.json", "new"), AtomicWriteError);
  fs::permissions(dir, fs::perms::owner_all);
  EXPECT_EQ(contents(dir / "a.json"), "old");
  EXPECT_EQ(filesIn(dir), 1);
}

TEST(AtomicFile, CommitMovesAFileWrittenElsewhere) {
  const fs::path dir = freshDir("fc_atomic_commit");
  std::ofstream(dir / "log.partial") << "rows";
  commitFile(dir / "log.partial", dir / "log.csv");
  EXPECT_EQ(contents(dir / "log.csv"), "rows");
  EXPECT_FALSE(fs::exists(dir / "log.partial"));
  EXPECT_THROW(commitFile(dir / "gone.partial", dir / "gone.csv"), AtomicWriteError);
}

}  // namespace
}  // namespace fc
