// `facecloner rig ...` end to end: exit codes (0 / 1 / 2) and messages as a shell user sees them.
#include "core/rig/rig_io.h"
#include "tests/rig/rig_test_util.h"

#include "tests/support/run_cli.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sys/wait.h>

namespace fc {
namespace {

namespace fs = std::filesystem;

using test::CliRun;

CliRun run(const std::string& args) { return test::runCli(FC_FACECLONER, args); }

struct CliRig : ::testing::Test {
  fs::path dir;
  std::string mesh = test::defaultAvatarPath().string();
  void SetUp() override {
    dir = fs::temp_directory_path() / ("fc_cli_rig_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string at(const char* name) const { return "'" + (dir / name).string() + "'"; }
};

TEST_F(CliRig, InitInfoWidthsDeform) {
  ASSERT_EQ(run("rig init '" + mesh + "' -o " + at("face.rig.json")).code, 0);
  const Rig rig = readRig(dir / "face.rig.json");
  EXPECT_EQ(rig.featureCount(), 16);
  EXPECT_EQ(rig.widthRule, WidthRule::Constant);
  EXPECT_NEAR(rig.widths[0].sigma, 8.1, 1e-3);  // 0.09 × the 90 mm eye-corner distance

  const CliRun info = run("rig info " + at("face.rig.json"));
  EXPECT_EQ(info.code, 0);
  EXPECT_NE(info.output.find("mesh check: OK"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("mouth_corner_left"), std::string::npos);

  ASSERT_EQ(run("rig widths " + at("face.rig.json") + " --rule mahalanobis-anisotropic --set mouth_corner_left=7.5").code, 0);
  const Rig edited = readRig(dir / "face.rig.json");
  EXPECT_EQ(edited.widthRule, WidthRule::MahalanobisAnisotropic);
  EXPECT_EQ(edited.effectiveRule(10), WidthRule::Manual);
  EXPECT_EQ(edited.effectiveSigma(10), 7.5);

  const std::string disp = std::string(FC_TEST_DATA_DIR) + "/rig/smile_displacements.json";
  const CliRun d = run("rig deform " + at("face.rig.json") + " --displacements '" + disp + "' -o " + at("smile.obj"));
  ASSERT_EQ(d.code, 0) << d.output;
  const AvatarMesh smile = loadAvatarMesh(dir / "smile.obj");
  const Positions moved = smile.positions(), rest = test::defaultAvatar().positions();
  EXPECT_NEAR((moved.row(291) - rest.row(291)).norm(), Eigen::Vector3d(3.5, 6.0, -2.5).norm(), 1e-3);  // left corner
  // The forehead, far from every feature point, barely moves (< 1% of the corner's 7.4).
  EXPECT_LT((moved.row(10) - rest.row(10)).norm(), 0.074);
}

TEST_F(CliRig, InitToStdoutIsARigFile) {
  const CliRun r = run("rig init '" + mesh + "' --no-eyelids --rule distribution");
  ASSERT_EQ(r.code, 0);
  const Rig rig = rigFromJson(nlohmann::json::parse(r.output));
  EXPECT_EQ(rig.featureCount(), 12);
  EXPECT_EQ(rig.widthRule, WidthRule::Distribution);
}

TEST_F(CliRig, BadUsageExitsTwoWithUsage) {
  // Three kinds, few runs: the studio build's facecloner loads VTK, ≈1 s per start on a busy machine.
  for (const std::string args : {"rig frobnicate", "rig widths x.json --rule magic", "rig deform r.json -o out.obj"}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("usage: facecloner rig"), std::string::npos) << args;
  }
}

TEST_F(CliRig, FailuresExitOneNamingFileAndField) {
  ASSERT_EQ(run("rig init '" + mesh + "' -o " + at("face.rig.json")).code, 0);
  CliRun r = run("rig init " + at("missing.obj"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("missing.obj"), std::string::npos);

  auto j = nlohmann::json::parse(std::ifstream(dir / "face.rig.json"));
  j["correspondences"][2]["vertex"] = 9999;
  std::ofstream(dir / "bad.json") << j.dump();
  r = run("rig info " + at("bad.json"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("bad.json: field 'correspondences[2].vertex'"), std::string::npos) << r.output;

  std::ofstream(dir / "disp.json") << R"({"nose_ring": [1, 2, 3]})";
  r = run("rig deform " + at("face.rig.json") + " --displacements " + at("disp.json") + " -o " + at("o.obj"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("nose_ring"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "o.obj"));
}

}  // namespace
}  // namespace fc
