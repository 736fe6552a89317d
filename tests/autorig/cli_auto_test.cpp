// `facecloner rig init` without a landmarks.json places the points itself, prints each with its
// confidence, and writes a rig that `rig info` accepts; --landmarks still wins; --auto forces it.
#include "tests/support/run_cli.h"

#include "core/mesh/builtin_avatars.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fc {
namespace {

namespace fs = std::filesystem;

TEST(RigInitAuto, AMeshWithoutLandmarksGetsAnAutoPlacedRig) {
  const fs::path dir = fs::temp_directory_path() / "fc_rig_init_auto";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path src = builtinAvatarPath("astronaut_face").parent_path();
  for (const char* f : {"astronaut_face.obj", "astronaut_face.mtl", "astronaut.png"}) fs::copy_file(src / f, dir / f);
  const std::string mesh = (dir / "astronaut_face.obj").string(), rig = (dir / "auto.rig.json").string();
  const auto init = test::runCli(FC_FACECLONER, "rig init '" + mesh + "' -o '" + rig + "'");
  ASSERT_EQ(init.code, 0) << init.output;
  EXPECT_NE(init.output.find("auto-placement: facing +Z"), std::string::npos) << init.output;
  EXPECT_NE(init.output.find("eye_outer_corner_right   vertex      33  confidence"), std::string::npos) << init.output;
  EXPECT_NE(init.output.find("16 of 16 points placed"), std::string::npos) << init.output;
  const auto info = test::runCli(FC_FACECLONER, "rig info '" + rig + "'");
  ASSERT_EQ(info.code, 0) << info.output;
  EXPECT_NE(info.output.find("mesh check: OK"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("mouth_corner_left"), std::string::npos) << info.output;

  // --landmarks wins (no placement run), and --auto with it is a usage error.
  const std::string lm = (src / "landmarks.json").string();
  const auto given = test::runCli(FC_FACECLONER, "rig init '" + mesh + "' --landmarks '" + lm + "' -o '" + rig + "'");
  EXPECT_EQ(given.code, 0) << given.output;
  EXPECT_EQ(given.output.find("auto-placement"), std::string::npos) << given.output;
  EXPECT_EQ(test::runCli(FC_FACECLONER, "rig init '" + mesh + "' --auto --landmarks '" + lm + "'").code, 2);
  // --auto forces it even where a landmarks.json sits beside the mesh.
  const auto forced = test::runCli(FC_FACECLONER, "rig init '" + builtinAvatarPath("astronaut_face").string() +
                                                      "' --auto -o '" + rig + "'");
  EXPECT_EQ(forced.code, 0) << forced.output;
  EXPECT_NE(forced.output.find("auto-placement: facing"), std::string::npos);
  // A mesh with no face: a clear error (exit 1), no rig.
  const fs::path octa = dir / "octahedron.obj";
  {
    std::ofstream o(octa);
    o << "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
         "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";
  }
  const auto none = test::runCli(FC_FACECLONER, "rig init '" + octa.string() + "' -o '" + (dir / "o.json").string() + "'");
  EXPECT_EQ(none.code, 1) << none.output;
  EXPECT_NE(none.output.find("no face found in any of the six axis views"), std::string::npos) << none.output;
  EXPECT_FALSE(fs::exists(dir / "o.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fc
