#include "core/rig/check_rig.h"
#include "core/rig/mesh_hash.h"
#include "core/rig/rig_error.h"
#include "core/rig/rig_io.h"
#include "tests/rig/rig_test_util.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>

namespace fc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("fc_rig_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

Rig richRig() {
  Rig rig = test::defaultRig(WidthRule::MahalanobisAnisotropic);
  rig.overrides[2] = 7.25;
  rig.overrides[9] = 0.1 + 0.2;  // a double that needs all 17 digits
  rig.rbf.polynomialDegree = 1;
  rig.clustering.seed = 0xfedcba9876543210ULL;
  return rig;
}

TEST(RigIo, RoundTripsExactly) {
  TempDir dir;
  const Rig rig = richRig();
  ASSERT_FALSE(rig.widths[0].metric.isIdentity(0));  // metrics are part of what must survive
  writeRig(rig, dir.path / "a.rig.json");
  const Rig back = readRig(dir.path / "a.rig.json");
  EXPECT_TRUE(back == rig);
  EXPECT_EQ(rigToJson(back), rigToJson(rig));
  for (size_t k = 0; k < rig.widths.size(); ++k) EXPECT_EQ(back.widths[k].sigma, rig.widths[k].sigma);
  EXPECT_EQ(back.overrides.at(9), 0.1 + 0.2);
  EXPECT_EQ(back.clustering.seed, 0xfedcba9876543210ULL);
}

TEST(RigIo, MeshPathMayContainAnything) {
  TempDir dir;
  Rig rig = richRig();
  rig.mesh.path = "odd \"@labels@\" name/ünï.obj";
  writeRig(rig, dir.path / "odd.json");
  EXPECT_TRUE(readRig(dir.path / "odd.json") == rig);
}

TEST(RigIo, CopiesShareLabelsUntilChanged) {
  const Rig a = test::defaultRig();
  Rig b = a;
  EXPECT_EQ(a.labels().data(), b.labels().data());  // a copy for undo does not copy the labels
  std::vector<int> l = b.labels();
  l[0] = (l[0] + 1) % b.featureCount();
  b.setLabels(l);
  EXPECT_NE(a.labels()[0], b.labels()[0]);
  EXPECT_TRUE(a != b);
}

TEST(RigIo, AtomicWriteReplacesAndLeavesNoTemporary) {
  TempDir dir;
  const fs::path p = dir.path / "r.json";
  { std::ofstream(p) << "old"; }
  writeRig(richRig(), p);
  EXPECT_NO_THROW(readRig(p));
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir.path)) {
    ++files;
    EXPECT_EQ(e.path().filename(), "r.json");
  }
  EXPECT_EQ(files, 1);
  EXPECT_THROW(writeRig(richRig(), dir.path / "missing" / "r.json"), RigError);
}

// Every malformed-file case names its field.
struct Malformed {
  const char* what;
  std::function<void(json&)> edit;
  const char* field;
};

TEST(RigIo, MalformedFilesNameTheField) {
  const json good = json::parse(rigToJson(richRig()).dump());
  const std::vector<Malformed> cases{
      {"not an object", [](json& j) { j = json::array(); }, "(top level)"},
      {"other format", [](json& j) { j["format"] = "blender"; }, "format"},
      {"unknown version", [](json& j) { j["version"] = 99; }, "version"},
      {"version as text", [](json& j) { j["version"] = "1"; }, "version"},
      {"missing mesh", [](json& j) { j.erase("mesh"); }, "mesh"},
      {"hash not a string", [](json& j) { j["mesh"]["hash"] = 5; }, "mesh.hash"},
      {"vertex as text", [](json& j) { j["correspondences"][3]["vertex"] = "12"; }, "correspondences[3].vertex"},
      {"vertex out of range", [](json& j) { j["correspondences"][0]["vertex"] = 468; }, "correspondences[0].vertex"},
      {"negative vertex", [](json& j) { j["correspondences"][1]["vertex"] = -1; }, "correspondences[1].vertex"},
      {"unknown feature", [](json& j) { j["correspondences"][2]["feature"] = "nose_ring"; }, "correspondences[2].feature"},
      {"duplicate feature", [](json& j) { j["correspondences"][1]["feature"] = j["correspondences"][0]["feature"]; }, "correspondences[1].feature"},
      {"shared vertex", [](json& j) { j["correspondences"][1]["vertex"] = j["correspondences"][0]["vertex"]; }, "correspondences[1].vertex"},
      {"labels short", [](json& j) { j["clusters"]["labels"].erase(0); }, "clusters.labels"},
      {"label out of range", [](json& j) { j["clusters"]["labels"][5] = 16; }, "clusters.labels[5]"},
      {"label not int", [](json& j) { j["clusters"]["labels"][7] = 1.5; }, "clusters.labels[7]"},
      {"kmeans seed negative", [](json& j) { j["clusters"]["kmeans"]["seed"] = -3; }, "clusters.kmeans.seed"},
      {"pin not bool", [](json& j) { j["clusters"]["kmeans"]["pin_centres"] = 1; }, "clusters.kmeans.pin_centres"},
      {"unknown rule", [](json& j) { j["widths"]["rule"] = "magic"; }, "widths.rule"},
      {"manual as rule", [](json& j) { j["widths"]["rule"] = "manual"; }, "widths.rule"},
      {"width count", [](json& j) { j["widths"]["clusters"].erase(0); }, "widths.clusters"},
      {"negative sigma", [](json& j) { j["widths"]["clusters"][4]["sigma"] = -2.0; }, "widths.clusters[4].sigma"},
      {"metric size", [](json& j) { j["widths"]["clusters"][0]["metric"] = {1, 2}; }, "widths.clusters[0].metric"},
      {"override cluster", [](json& j) { j["widths"]["overrides"][0]["cluster"] = 40; }, "widths.overrides[0].cluster"},
      {"override sigma", [](json& j) { j["widths"]["overrides"][0]["sigma"] = 0; }, "widths.overrides[0].sigma"},
      {"polynomial degree", [](json& j) { j["rbf"]["polynomial_degree"] = 3; }, "rbf.polynomial_degree"},
      {"missing rbf member", [](json& j) { j["rbf"].erase("condition_limit"); }, "rbf.condition_limit"},
  };
  for (const auto& c : cases) {
    json j = good;
    c.edit(j);
    try {
      rigFromJson(j);
      ADD_FAILURE() << c.what << ": accepted";
    } catch (const RigError& e) {
      EXPECT_EQ(e.field(), c.field) << c.what << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos) << c.what;
    }
  }
}

TEST(RigIo, FileErrorsNameTheFile) {
  TempDir dir;
  const fs::path p = dir.path / "broken.json";
  { std::ofstream(p) << "{\"format\": \"facecloner-rig\", "; }
  try {
    readRig(p);
    FAIL();
  } catch (const RigError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("JSON"), std::string::npos);
  }
  json j = json::parse(rigToJson(richRig()).dump());
  j["version"] = 2;
  { std::ofstream(p) << j.dump(); }
  try {
    readRig(p);
    FAIL();
  } catch (const RigError& e) {
    EXPECT_EQ(e.field(), "version");
    EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos);
  }
  EXPECT_THROW(readRig(dir.path / "absent.json"), RigError);
}

TEST(RigIo, RigRefusesAnotherMesh) {
  const Rig rig = richRig();
  EXPECT_NO_THROW(checkRigMatchesMesh(rig, test::defaultAvatar()));
  const AvatarMesh suzanne = loadAvatarMesh(std::filesystem::path(FC_SOURCE_RESOURCE_DIR) / "avatars/suzanne/suzanne.obj");
  try {
    checkRigMatchesMesh(rig, suzanne);
    FAIL();
  } catch (const RigError& e) {
    EXPECT_EQ(e.field(), "mesh.vertices");
  }
  AvatarMesh edited = test::defaultAvatar();
  Positions p = edited.positions();
  p(100, 1) += 0.5;
  edited.setPositions(p);
  EXPECT_NE(meshHash(edited), meshHash(test::defaultAvatar()));
  try {
    checkRigMatchesMesh(rig, edited);
    FAIL();
  } catch (const RigError& e) {
    EXPECT_EQ(e.field(), "mesh.hash");
  }
}

TEST(RigIo, MeshPathIsRelativeToTheRigFile) {
  TempDir dir;
  fs::create_directories(dir.path / "rigs");
  const fs::path mesh = dir.path / "meshes" / "face.obj";
  const fs::path rigFile = dir.path / "rigs" / "face.rig.json";
  EXPECT_EQ(rigMeshPathFor(mesh, rigFile), "../meshes/face.obj");
  Rig rig;
  rig.mesh.path = "../meshes/face.obj";
  EXPECT_EQ(fs::weakly_canonical(resolveRigMeshPath(rig, rigFile)), fs::weakly_canonical(mesh));
  EXPECT_EQ(rigMeshPathFor("/usr/share/face.obj", rigFile), "/usr/share/face.obj");  // only "/" in common
  rig.mesh.path = "/abs/face.obj";
  EXPECT_EQ(resolveRigMeshPath(rig, rigFile), fs::path("/abs/face.obj"));
}

// Issue 20: a rig saved with both paths finds its mesh when the rig alone moves (absolute),
// when both move together (relative), and when both were copied into one folder (beside it).
TEST(RigIo, MeshIsFoundWhenTheRigOrBothMove) {
  TempDir dir;
  fs::create_directories(dir.path / "meshes");
  fs::create_directories(dir.path / "rigs");
  std::ofstream(dir.path / "meshes" / "face.obj") << "v 0 0 0\n";
  Rig rig;
  rig.mesh.path = rigMeshPathFor(dir.path / "meshes" / "face.obj", dir.path / "rigs" / "face.rig.json");
  rig.mesh.absolutePath = (dir.path / "meshes" / "face.obj").string();
  rig.mesh.hash = "x";
  rig.mesh.vertexCount = 1;
  // The field round-trips, and files without it still read (it is optional).
  auto j = rigToJson(rig);
  EXPECT_EQ(j["mesh"]["absolute_path"], rig.mesh.absolutePath);
  // The rig alone moves deeper: its relative path misses, the absolute one is used.
  EXPECT_EQ(resolveRigMeshPath(rig, dir.path / "a" / "b" / "face.rig.json"), fs::path(rig.mesh.absolutePath));
  // Both move together: the relative path wins over the (now stale) absolute one.
  fs::create_directories(dir.path / "moved");
  fs::rename(dir.path / "meshes", dir.path / "moved" / "meshes");
  EXPECT_EQ(fs::weakly_canonical(resolveRigMeshPath(rig, dir.path / "moved" / "rigs" / "face.rig.json")),
            fs::weakly_canonical(dir.path / "moved" / "meshes" / "face.obj"));
  // Both copied into one folder: the mesh's name beside the rig.
  fs::create_directories(dir.path / "flat");
  fs::copy_file(dir.path / "moved" / "meshes" / "face.obj", dir.path / "flat" / "face.obj");
  EXPECT_EQ(resolveRigMeshPath(rig, dir.path / "flat" / "face.rig.json"), dir.path / "flat" / "face.obj");
  // Nowhere: the path as written, for the error message.
  EXPECT_EQ(resolveRigMeshPath(rig, dir.path / "none" / "face.rig.json"), dir.path / "none" / rig.mesh.path);
}

TEST(RigIo, ACutOffFileIsSaidInWords) {
  TempDir dir;
  writeRig(richRig(), dir.path / "a.rig.json");
  std::ifstream in(dir.path / "a.rig.json");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(dir.path / "cut.rig.json") << text.substr(0, text.size() / 3);
  try {
    readRig(dir.path / "cut.rig.json");
    FAIL() << "a cut-off rig was read";
  } catch (const RigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("ends before the rig does"), std::string::npos) << m;
    EXPECT_EQ(m.find("json.exception"), std::string::npos) << m;
    EXPECT_NE(m.find("cut.rig.json"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace fc
