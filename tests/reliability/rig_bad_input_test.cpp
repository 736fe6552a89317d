// Bad rig files, systematically: every member removed, every value replaced by each wrong
// type, integers past 2^63, duplicate assignments, future versions, documents nested too
// deep to recurse into, and a mesh that changed since the rig was made. Every case must be
// a RigError naming the field; no other exception type may escape.
#include "core/mesh/save_avatar_mesh.h"
#include "core/rig/mesh_hash.h"
#include "core/rig/rig_error.h"
#include "core/rig/rig_io.h"
#include "tests/reliability/reliability_util.h"
#include "tests/rig/rig_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

namespace fc {
namespace {

using nlohmann::json;
using test::ScratchDir;

// A valid rig document (the default avatar's) as a mutable JSON tree.
const json& goodRig() {
  static const json j = json::parse(rigToJson(test::defaultRig()).dump());
  return j;
}

// Calls f(path, value) for every object member and the first two elements of every array,
// with the field path as RigError spells it ("correspondences[1].vertex").
void forEachField(const json& j, const std::string& path, const std::function<void(const std::string&, const json::json_pointer&)>& f,
                  const json::json_pointer& ptr = json::json_pointer()) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string p = path.empty() ? it.key() : path + "." + it.key();
      f(p, ptr / it.key());
      forEachField(*it, p, f, ptr / it.key());
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < std::min<std::size_t>(2, j.size()); ++i) {
      const std::string p = path + "[" + std::to_string(i) + "]";
      f(p, ptr / i);
      forEachField(j[i], p, f, ptr / i);
    }
  }
}

// Members the reader does not read (written for people, e.g. the MPEG-4 id).
bool informational(const std::string& path) { return path.find(".mpeg4") != std::string::npos; }
bool optional(const std::string& path) { return informational(path) || path.find(".metric") != std::string::npos; }

// The RigError field for j, or "" when j is accepted. Any other exception fails the test.
std::string fieldOf(const json& j, bool* accepted = nullptr) {
  try {
    rigFromJson(j);
  } catch (const RigError& e) {
    if (accepted) *accepted = false;
    return e.field();
  }
  if (accepted) *accepted = true;
  return "";
}

TEST(RigBadInput, EveryMissingMemberIsNamed) {
  int tried = 0;
  forEachField(goodRig(), "", [&](const std::string& path, const json::json_pointer& ptr) {
    if (path.back() == ']' || optional(path)) return;  // array elements change sizes, tested below
    json j = goodRig();
    j[ptr.parent_pointer()].erase(ptr.back());
    EXPECT_EQ(fieldOf(j), path) << "without " << path;
    ++tried;
  });
  EXPECT_GT(tried, 25);
}

TEST(RigBadInput, EveryWrongTypeIsNamed) {
  const std::vector<json> wrong{nullptr, true, "text", 1.5, json::object(), json::array({1, 2})};
  const auto category = [](const json& v) {
    if (v.is_number_integer()) return 1;
    if (v.is_number()) return 2;
    return 3 + int(v.type());
  };
  int tried = 0;
  forEachField(goodRig(), "", [&](const std::string& path, const json::json_pointer& ptr) {
    if (informational(path)) return;
    const json& original = goodRig()[ptr];
    for (const json& w : wrong) {
      // A float where a float is expected (or an int where a float is) is the right type.
      if (category(w) == category(original) || (original.is_number_float() && w.is_number())) continue;
      json j = goodRig();
      j[ptr] = w;
      bool accepted = false;
      const std::string field = fieldOf(j, &accepted);
      EXPECT_FALSE(accepted) << path << " = " << w.dump();
      // An element of the wrong type is named by the element, or by the member it lacks.
      EXPECT_EQ(field.rfind(path, 0), 0u) << path << " = " << w.dump() << " blamed " << field;
      ++tried;
    }
  });
  EXPECT_GT(tried, 150);
}

TEST(RigBadInput, IntegersBeyondSigned64BitsAreOutOfRange) {
  // 2^64-1 parses as an unsigned integer; read as a signed one it would be -1, a valid label.
  for (const char* ptr : {"/clusters/labels/0", "/rbf/polynomial_degree", "/correspondences/0/vertex",
                          "/widths/overrides/0/cluster", "/version", "/mesh/vertices"}) {
    json j = goodRig();
    if (j.contains(json::json_pointer("/widths/overrides/0")) == false)
      j["widths"]["overrides"] = json::array({{{"cluster", 0}, {"sigma", 2.0}}});
    ASSERT_NO_THROW(rigFromJson(j));
    j[json::json_pointer(ptr)] = 18446744073709551615ULL;
    bool accepted = false;
    fieldOf(j, &accepted);
    EXPECT_FALSE(accepted) << ptr;
  }
}

TEST(RigBadInput, DuplicateAssignmentsAreNamed) {
  json j = goodRig();
  j["correspondences"][4]["feature"] = j["correspondences"][2]["feature"];
  EXPECT_EQ(fieldOf(j), "correspondences[4].feature");
  j = goodRig();
  j["correspondences"][5]["vertex"] = j["correspondences"][0]["vertex"];
  EXPECT_EQ(fieldOf(j), "correspondences[5].vertex");
  j = goodRig();
  j["widths"]["overrides"] = json::array({{{"cluster", 3}, {"sigma", 2.0}}, {{"cluster", 3}, {"sigma", 4.0}}});
  EXPECT_EQ(fieldOf(j), "widths.overrides[1].cluster");
}

TEST(RigBadInput, OutOfRangeIndicesAreNamed) {
  const int n = goodRig()["mesh"]["vertices"].get<int>();
  const int k = int(goodRig()["correspondences"].size());
  const std::vector<std::pair<std::string, json>> cases{
      {"/correspondences/3/vertex", n}, {"/correspondences/3/vertex", -1}, {"/clusters/labels/9", k},
      {"/clusters/labels/9", -2},       {"/rbf/polynomial_degree", 2},    {"/mesh/vertices", 0},
      {"/clusters/kmeans/sample_size", -1}};
  for (const auto& [ptr, value] : cases) {
    json j = goodRig();
    j[json::json_pointer(ptr)] = value;
    std::string field = ptr.substr(1);
    for (auto& c : field) c = c == '/' ? '.' : c;
    const std::string got = fieldOf(j);
    EXPECT_FALSE(got.empty()) << ptr << " = " << value;
    // The name is the JSON path with [i] for array elements: compare without the punctuation.
    std::string plain = got;
    for (auto& c : plain) c = (c == '[' || c == ']') ? '.' : c;
    plain.erase(std::unique(plain.begin(), plain.end(), [](char a, char b) { return a == '.' && b == '.'; }), plain.end());
    if (!plain.empty() && plain.back() == '.') plain.pop_back();
    if (ptr == "/mesh/vertices") EXPECT_EQ(got, "mesh.vertices");
    else EXPECT_EQ(plain, field) << ptr << " = " << value << " blamed " << got;
  }
}

TEST(RigBadInput, FutureVersionSaysWhichVersionThisBuildReads) {
  for (int v : {2, 99, 1 << 30}) {
    json j = goodRig();
    j["version"] = v;
    try {
      rigFromJson(j);
      FAIL() << "version " << v << " accepted";
    } catch (const RigError& e) {
      EXPECT_EQ(e.field(), "version");
      EXPECT_NE(std::string(e.what()).find("reads version 1"), std::string::npos) << e.what();
    }
  }
}

TEST(RigBadInput, UnreadableDocumentsAreRigErrors) {
  ScratchDir dir;
  const std::string good = goodRig().dump();
  const std::vector<std::pair<std::string, std::string>> files{
      {"empty.json", ""},
      {"truncated.json", good.substr(0, good.size() / 2)},
      {"binary.json", std::string("\x00\xff\xfe{\x01", 5)},
      {"deep.json", std::string(200000, '[') + std::string(200000, ']')},
      {"deep_object.json", "{\"format\":" + std::string(100000, '[') + std::string(100000, ']') + "}"},
      {"trailing.json", good + "garbage"}};
  for (const auto& [name, bytes] : files) {
    try {
      readRig(dir.write(name, bytes));
      ADD_FAILURE() << name << " accepted";
    } catch (const RigError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

TEST(RigBadInput, HugeVertexCountWithoutLabelsFailsFast) {
  json j = goodRig();
  j["mesh"]["vertices"] = 1 << 30;
  EXPECT_EQ(fieldOf(j), "clusters.labels");
}

TEST(RigBadInput, MeshChangedSinceTheRigWasMade) {
  ScratchDir dir;
  AvatarMesh mesh = loadAvatarMesh(test::defaultAvatarPath());
  const auto meshPath = dir.path / "face.obj";
  saveAvatarMesh(mesh, meshPath);
  Rig rig = test::defaultRig();
  rig.mesh.path = "face.obj";
  rig.mesh.hash = meshHash(loadAvatarMesh(meshPath));
  const auto rigPath = dir.path / "face.rig.json";
  writeRig(rig, rigPath);
  ASSERT_NO_THROW(loadRigMesh(readRig(rigPath), rigPath));

  const auto expectField = [&](const char* what, const char* field) {
    try {
      loadRigMesh(readRig(rigPath), rigPath);
      ADD_FAILURE() << what << ": accepted";
    } catch (const RigError& e) {
      EXPECT_EQ(e.field(), field) << what << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("face.rig.json"), std::string::npos) << what;
    }
  };
  // One vertex nudged by a micrometre.
  AvatarMesh moved = mesh;
  auto p = moved.mesh.point(moved.mesh.vertex_handle(100));
  p[0] += 1e-3f;
  moved.mesh.set_point(moved.mesh.vertex_handle(100), p);
  saveAvatarMesh(moved, meshPath);
  expectField("moved vertex", "mesh.hash");
  // Another mesh with another vertex count.
  saveAvatarMesh(loadAvatarMesh(builtinAvatarPath("suzanne")), meshPath);
  expectField("other mesh", "mesh.vertices");
  // The mesh file is gone: that is the mesh loader's typed error, naming the mesh file.
  std::filesystem::remove(meshPath);
  EXPECT_THROW(loadRigMesh(readRig(rigPath), rigPath), MeshError);
}

}  // namespace
}  // namespace fc
