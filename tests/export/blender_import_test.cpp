// The exported take in a real client: Debian's Blender, headless, imports the .glb with its
// own glTF importer, the PC2 through its Mesh Cache modifier on the rest OBJ, and the BVH with
// its BVH importer (blender_check.py); at several frames the evaluated vertices must equal the
// studio's deformed and posed avatar within 1e-3 IOD and the head joint's rotation within 0.1°.
// Blender is a large install: scripts/test.sh installs it (setup.sh --test-clients); a
// machine without it skips this test and says so.
#include "core/export/motion_capture.h"
#include "core/export/point_cache.h"
#include "core/export/take_export.h"
#include "tests/export/take_fixture.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

namespace fc {
namespace {

namespace fs = std::filesystem;

bool haveBlender() { return std::system("command -v blender >/dev/null 2>&1") == 0; }

TEST(BlenderImport, GlbPc2AndBvhReproduceTheStudiosAvatarAndHead) {
  if (!haveBlender()) GTEST_SKIP() << "blender is not installed (scripts/setup.sh --test-clients installs it)";
  testing::TakeFixture fx(24);
  const fs::path dir = fs::temp_directory_path() / ("fc_blender_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  exportTake(ExportFormat::Glb, fx.take, fx.rig, fx.mesh, dir / "take.glb");
  exportTake(ExportFormat::Pc2, fx.take, fx.rig, fx.mesh, dir / "take.pc2");
  exportTake(ExportFormat::Bvh, fx.take, fx.rig, fx.mesh, dir / "take.bvh");

  nlohmann::json exp;
  const double t0 = fx.take.frames.front().timeSec;
  for (int i : {0, 5, 11, 17, 23}) {
    const TakeFrame& f = fx.take.frames[size_t(i)];
    const PositionsF p = posedTakeFrame(f, fx.retargeter->deformer());
    nlohmann::json pos = nlohmann::json::array();
    for (int v = 0; v < p.rows(); ++v) pos.push_back({p(v, 0), p(v, 1), p(v, 2)});
    exp["frames"].push_back({{"index", i}, {"time", f.timeSec - t0}, {"positions", pos}});
  }
  const Eigen::Vector3d c = fx.retargeter->restCentre();
  for (const TakeFrame& f : fx.take.frames) {
    const Eigen::Matrix3d R = f.avatarTransform.rotation();
    const Eigen::Vector3d j = f.avatarTransform * c;
    exp["bvh"].push_back({{"rotation", {{R(0, 0), R(0, 1), R(0, 2)}, {R(1, 0), R(1, 1), R(1, 2)}, {R(2, 0), R(2, 1), R(2, 2)}}},
                          {"position", {j.x(), j.y(), j.z()}}});
  }
  std::ofstream(dir / "expected.json") << exp.dump();

  const std::string cmd = "blender -b --factory-startup --python '" FC_BLENDER_CHECK_SCRIPT "' -- '" + dir.string() +
                          "' > '" + (dir / "blender.log").string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(dir / "result.json");
  ASSERT_TRUE(in) << "Blender wrote no result (exit " << rc << "); see " << (dir / "blender.log");
  const nlohmann::json r = nlohmann::json::parse(in);
  std::cout << "blender: " << r.dump() << "\n";
  const double iod = fx.retargeter->interOcular();
  EXPECT_GT(r["glb_shape_keys"].get<int>(), 0);
  EXPECT_LT(r["glb_max_error"].get<double>() / iod, 1e-3) << r["glb_note"];
  EXPECT_LT(r["pc2_max_error"].get<double>() / iod, 1e-3) << r["pc2_note"];
  EXPECT_LT(r["bvh_max_angle_deg"].get<double>(), 0.1);
  EXPECT_GT(r["bvh_largest_turn_deg"].get<double>(), 10.0);  // Blender did play the head's motion
  EXPECT_LT(r["bvh_max_position_error"].get<double>() / iod, 1e-3);
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace fc
