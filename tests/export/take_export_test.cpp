// core/export: every format written from one take and read back by an independent reader
// (tinygltf for the .glb, hand-written parsers of the PC2 / BVH / CSV layouts), checked
// against the studio's own deformation (RbfDeformer + the avatar's rigid transform).
#include "core/export/glb_writer.h"
#include "core/export/live_link_csv.h"
#include "core/export/motion_capture.h"
#include "core/export/point_cache.h"
#include "core/export/take_export.h"
#include "core/mesh/atomic_file.h"
#include "tests/export/take_fixture.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "tests/export/glb_check.h"
#include "tests/export/pc2_reader.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

namespace fc {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("fc_export_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

template <typename T>
std::vector<T> accessorData(const tinygltf::Model& m, int accessor, int components) {
  const auto& a = m.accessors[size_t(accessor)];
  const auto& v = m.bufferViews[size_t(a.bufferView)];
  const auto* p = m.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
  std::vector<T> out(a.count * size_t(components));
  std::memcpy(out.data(), p, out.size() * sizeof(T));
  return out;
}

TEST(GlbExport, TinygltfReadsBackMorphTargetsWhoseWeightedSumIsTheStudiosDeformation) {
  testing::TakeFixture fx;
  const fs::path dir = tempDir("glb");
  const ExportResult r = exportTake(ExportFormat::Glb, fx.take, fx.rig, fx.mesh, dir / "take.glb");
  ASSERT_EQ(r.written.size(), 1u);

  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  const std::string file = slurp(dir / "take.glb");
  ASSERT_TRUE(testing::loadGlb(loader, m, std::vector<unsigned char>(file.begin(), file.end()), &err, &warn)) << err;
  // Every index and byte range accessorData follows is inside the model (fuzz_glb checks the
  // same on damaged files).
  ASSERT_EQ(testing::glbModelProblem(m), "");
  ASSERT_EQ(m.meshes.size(), 1u);
  const auto& prim = m.meshes[0].primitives.at(0);
  const int n = fx.mesh.vertexCount();
  const auto rest = accessorData<float>(m, prim.attributes.at("POSITION"), 3);
  ASSERT_EQ(int(rest.size()), 3 * n);
  ASSERT_EQ(int(prim.targets.size()), r.morphTargets);
  EXPECT_GT(r.morphTargets, fx.rig.featureCount());  // several centres move along several axes
  ASSERT_TRUE(m.meshes[0].extras.Has("targetNames"));
  const auto& names = m.meshes[0].extras.Get("targetNames");
  ASSERT_EQ(int(names.ArrayLen()), r.morphTargets);
  EXPECT_NE(names.Get(0).Get<std::string>().find('_'), std::string::npos);
  // The texture travels inside the file.
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_GT(m.images[0].width, 0);

  std::vector<std::vector<float>> targets;
  for (const auto& t : prim.targets) targets.push_back(accessorData<float>(m, t.at("POSITION"), 3));

  ASSERT_EQ(m.animations.size(), 1u);
  const auto& anim = m.animations[0];
  std::map<std::string, const tinygltf::AnimationSampler*> byPath;
  for (const auto& c : anim.channels) {
    EXPECT_EQ(c.target_node, 0);
    byPath[c.target_path] = &anim.samplers[size_t(c.sampler)];
  }
  ASSERT_TRUE(byPath.count("weights") && byPath.count("translation") && byPath.count("rotation"));
  const auto times = accessorData<float>(m, byPath["weights"]->input, 1);
  const auto weights = accessorData<float>(m, byPath["weights"]->output, 1);
  const auto tr = accessorData<float>(m, byPath["translation"]->output, 3);
  const auto rot = accessorData<float>(m, byPath["rotation"]->output, 4);
  ASSERT_EQ(times.size(), fx.take.frames.size());
  EXPECT_FLOAT_EQ(times[0], 0.0f);

  const double iod = fx.retargeter->interOcular();
  double worst = 0;
  for (size_t i = 0; i < fx.take.frames.size(); ++i) {
    EXPECT_NEAR(times[i], fx.take.frames[i].timeSec - fx.take.frames[0].timeSec, 1e-5);
    const PositionsF expected = posedTakeFrame(fx.take.frames[i], fx.retargeter->deformer());
    const Eigen::Quaterniond q(rot[4 * i + 3], rot[4 * i], rot[4 * i + 1], rot[4 * i + 2]);
    const Eigen::Vector3d t(tr[3 * i], tr[3 * i + 1], tr[3 * i + 2]);
    for (int v = 0; v < n; ++v) {
      Eigen::Vector3d p(rest[3 * size_t(v)], rest[3 * size_t(v) + 1], rest[3 * size_t(v) + 2]);
      for (size_t k = 0; k < targets.size(); ++k) {
        const float w = weights[i * targets.size() + k];
        ASSERT_GE(w, 0.0f);
        ASSERT_LE(w, 1.0f);  // Blender's default shape-key range
        for (int c = 0; c < 3; ++c) p[c] += double(w) * targets[k][3 * size_t(v) + size_t(c)];
      }
      const Eigen::Vector3d posed = q.normalized() * p + t;
      worst = std::max(worst, (posed - expected.row(v).cast<double>().transpose()).norm() / iod);
    }
  }
  EXPECT_LT(worst, 1e-4) << "largest vertex error in IOD";
  std::cout << "glb: " << r.morphTargets << " targets, worst vertex error " << worst << " IOD\n";
  fs::remove_all(dir);
}

// The fuzz_glb corpus through the test's reader: the seeds (real exports) load and are
// well-formed; finding #29 — an image whose bufferView reaches past the buffer, which
// tinygltf 2.7 handed to stb_image unchecked (heap over-read) — is refused before tinygltf.
TEST(GlbRead, CorpusSeedsLoadAndTheImageViewPastItsBufferIsRefusedBeforeTinygltf) {
  int seeds = 0;
  for (const auto& e : fs::directory_iterator(fs::path(FC_FUZZ_CORPUS_DIR) / "fuzz_glb")) {
    const std::string name = e.path().filename().string();
    const std::string bytes = slurp(e.path());
    tinygltf::TinyGLTF loader;
    tinygltf::Model m;
    std::string err, warn;
    const bool ok = testing::loadGlb(loader, m, std::vector<unsigned char>(bytes.begin(), bytes.end()), &err, &warn);
    if (name.rfind("octahedron_", 0) == 0) {
      ++seeds;
      EXPECT_TRUE(ok) << name << ": " << err;
      EXPECT_EQ(testing::glbModelProblem(m), "") << name;
    } else if (name == "regression-image-view-past-its-buffer.glb") {
      EXPECT_FALSE(ok);
      EXPECT_NE(err.find("reaches past the end of its buffer"), std::string::npos) << err;
    }
  }
  EXPECT_EQ(seeds, 3);
}

TEST(Pc2Export, HeaderAndEveryFramesPositionsAreTheDeformedPosedAvatar) {
  testing::TakeFixture fx(10);
  const fs::path dir = tempDir("pc2");
  const ExportResult r = exportTake(ExportFormat::Pc2, fx.take, fx.rig, fx.mesh, dir / "take.pc2");
  ASSERT_EQ(r.written.size(), 2u);
  EXPECT_TRUE(fs::exists(dir / "take.obj"));
  const std::string b = slurp(dir / "take.pc2");
  const int n = fx.mesh.vertexCount(), frames = int(fx.take.frames.size());
  ASSERT_EQ(b.size(), 32u + size_t(frames) * size_t(n) * 12);
  // The independent reader fuzz_pc2 checks (tests/export/pc2_reader.h) agrees with the layout.
  const testing::Pc2 cache = testing::readPc2(b);
  EXPECT_EQ(cache.vertices, n);
  EXPECT_EQ(cache.frames, frames);
  EXPECT_EQ(cache.sampling, 1.0f);
  EXPECT_EQ(std::memcmp(b.data(), "POINTCACHE2\0", 12), 0);
  int32_t version, count, nframes;
  float start, sampling;
  std::memcpy(&version, b.data() + 12, 4);
  std::memcpy(&count, b.data() + 16, 4);
  std::memcpy(&start, b.data() + 20, 4);
  std::memcpy(&sampling, b.data() + 24, 4);
  std::memcpy(&nframes, b.data() + 28, 4);
  EXPECT_EQ(version, 1);
  EXPECT_EQ(count, n);
  EXPECT_EQ(nframes, frames);
  EXPECT_EQ(start, 0.0f);
  EXPECT_EQ(sampling, 1.0f);
  for (int i = 0; i < frames; ++i) {
    const PositionsF expected = posedTakeFrame(fx.take.frames[size_t(i)], fx.retargeter->deformer());
    PositionsF got(n, 3);
    std::memcpy(got.data(), b.data() + 32 + size_t(i) * size_t(n) * 12, size_t(n) * 12);
    EXPECT_EQ((got - expected).cwiseAbs().maxCoeff(), 0.0f) << "frame " << i;
    EXPECT_EQ(std::memcmp(cache.frame(i), got.data(), size_t(n) * 12), 0) << "frame " << i;
  }
  // The posed frames differ from the rest mesh: the cache carries the motion.
  EXPECT_GT((posedTakeFrame(fx.take.frames[3], fx.retargeter->deformer()) - fx.retargeter->deformer().restF()).norm(), 1.0f);
  fs::remove_all(dir);
}

// R = Rz·Rx·Ry from BVH's "Zrotation Xrotation Yrotation" channels, degrees.
Eigen::Matrix3d zxy(double z, double x, double y) {
  const double d = M_PI / 180;
  return (Eigen::AngleAxisd(z * d, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(x * d, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(y * d, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

TEST(BvhExport, HeadJointReproducesTheAvatarsRigidMotion) {
  testing::TakeFixture fx(30);
  const Eigen::Vector3d c = fx.retargeter->restCentre();
  std::istringstream in(takeBvh(fx.take, c, fx.retargeter->interOcular()));
  std::string word;
  double ox, oy, oz;
  in >> word;
  EXPECT_EQ(word, "HIERARCHY");
  in >> word >> word;
  EXPECT_EQ(word, "Head");
  in >> word >> word >> ox >> oy >> oz;
  EXPECT_NEAR((Eigen::Vector3d(ox, oy, oz) - c).norm(), 0, 1e-6);
  while (in >> word && word != "MOTION") {
  }
  int frames;
  double dt;
  in >> word >> frames >> word >> word >> dt;
  ASSERT_EQ(frames, int(fx.take.frames.size()));
  EXPECT_NEAR(dt, 1.0 / 30, 1e-3);
  double worstDeg = 0, worstPos = 0;
  for (const TakeFrame& f : fx.take.frames) {
    double px, py, pz, rz, rx, ry;
    in >> px >> py >> pz >> rz >> rx >> ry;
    const Eigen::Matrix3d R = zxy(rz, rx, ry);
    worstDeg = std::max(worstDeg, Eigen::AngleAxisd(R.transpose() * f.avatarTransform.rotation()).angle() * 180 / M_PI);
    // Joint at c rotated by R and moved to p: the avatar's rigid motion of every point.
    const Eigen::Vector3d probe = c + Eigen::Vector3d(30, -20, 10);
    const Eigen::Vector3d viaBvh = Eigen::Vector3d(px, py, pz) + R * (probe - c);
    worstPos = std::max(worstPos, (viaBvh - f.avatarTransform * probe).norm());
  }
  EXPECT_LT(worstDeg, 1e-4);
  EXPECT_LT(worstPos, 1e-4);
}

TEST(LiveLinkCsvExport, LayoutIsLiveLinkFacesAndWeightsAreInRange) {
  testing::TakeFixture fx(12);
  const std::string csv = takeLiveLinkCsv(fx.take, {});
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("Timecode,BlendShapeCount,EyeBlinkLeft,EyeLookDownLeft,", 0), 0u);
  EXPECT_NE(line.find(",JawOpen,MouthClose,MouthFunnel,MouthPucker,MouthRight,MouthLeft,MouthSmileLeft,"), std::string::npos);
  EXPECT_NE(line.find(",TongueOut,HeadYaw,HeadPitch,HeadRoll,LeftEyeYaw,"), std::string::npos);
  const auto columns = [](const std::string& l) { return int(std::count(l.begin(), l.end(), ',')) + 1; };
  EXPECT_EQ(columns(line), 2 + 52 + 9);
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(columns(line), 2 + 52 + 9);
    std::istringstream cells(line);
    std::string cell;
    std::getline(cells, cell, ',');
    EXPECT_EQ(cell.size(), 15u) << cell;  // HH:MM:SS:FF.mmm
    std::getline(cells, cell, ',');
    EXPECT_EQ(cell, "61");
    for (int s = 0; s < 52; ++s) {
      std::getline(cells, cell, ',');
      const double w = std::stod(cell);
      EXPECT_GE(w, 0);
      EXPECT_LE(w, 1);
    }
  }
  EXPECT_EQ(rows, 12);
}

TEST(TakeExport, TakeOfAnotherMeshOrRigIsRefusedAndNothingIsWritten) {
  testing::TakeFixture fx(4);
  const fs::path dir = tempDir("refuse");
  Take other = fx.take;
  other.meshHash = "0123456789abcdef";
  EXPECT_THROW(exportTake(ExportFormat::Glb, other, fx.rig, fx.mesh, dir / "a.glb"), std::runtime_error);
  Take fewer = fx.take;
  fewer.featureCount -= 1;
  EXPECT_THROW(exportTake(ExportFormat::Bvh, fewer, fx.rig, fx.mesh, dir / "a.bvh"), std::runtime_error);
  Take none = fx.take;
  none.frames.clear();
  EXPECT_THROW(exportTake(ExportFormat::Pc2, none, fx.rig, fx.mesh, dir / "a.pc2"), std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir));
  // An unwritable place: a clear error naming the path, no temporary left behind.
  fs::create_directories(dir / "ro");
  fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  if (::geteuid() != 0) {
    try {
      exportTake(ExportFormat::Glb, fx.take, fx.rig, fx.mesh, dir / "ro" / "a.glb");
      ADD_FAILURE() << "no error for an unwritable folder";
    } catch (const AtomicWriteError& e) {
      EXPECT_NE(std::string(e.what()).find("a.glb"), std::string::npos);
    }
    EXPECT_TRUE(fs::is_empty(dir / "ro"));
  }
  fs::permissions(dir / "ro", fs::perms::owner_all);
  fs::remove_all(dir);
}

TEST(TakeFile, StudioTakeAndAnimationJsonBothReadBack) {
  testing::TakeFixture fx(5);
  const Take back = takeFromJson(takeToJson(fx.take));
  ASSERT_EQ(back.frames.size(), fx.take.frames.size());
  EXPECT_EQ(back.meshHash, fx.take.meshHash);
  EXPECT_TRUE(back.frames[2].avatarTransform.matrix().isApprox(fx.take.frames[2].avatarTransform.matrix()));
  EXPECT_TRUE(back.frames[2].displacements.isApprox(fx.take.frames[2].displacements));
  // anim.json's layout (CloneRecorder::frameJson).
  nlohmann::json anim = {{"mesh_hash", fx.take.meshHash}, {"frames", nlohmann::json::array()}};
  for (const auto& f : fx.take.frames) {
    nlohmann::json d = nlohmann::json::array(), dv = nlohmann::json::array(), m = nlohmann::json::array();
    for (int k = 0; k < f.displacements.rows(); ++k) d.push_back({f.displacements(k, 0), f.displacements(k, 1), f.displacements(k, 2)});
    for (int k = 0; k < f.dv.rows(); ++k) dv.push_back({f.dv(k, 0), f.dv(k, 1), f.dv(k, 2)});
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m.push_back(f.avatarTransform.matrix()(r, c));
    const auto& q = f.pose.rotation;
    anim["frames"].push_back({{"time", f.timeSec}, {"track_status", "tracked"},
                              {"pose", {{"rotation", {q.w(), q.x(), q.y(), q.z()}}, {"translation", {0, 0, 600}}}},
                              {"dv", dv}, {"displacements", d}, {"avatar_transform", m}});
  }
  const Take a = takeFromJson(anim);
  ASSERT_EQ(a.frames.size(), fx.take.frames.size());
  EXPECT_EQ(a.featureCount, fx.take.featureCount);
  EXPECT_TRUE(a.frames[4].displacements.isApprox(fx.take.frames[4].displacements));
  anim["frames"][0].erase("displacements");
  try {
    takeFromJson(anim);
    ADD_FAILURE() << "an anim.json without displacements was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("displacements"), std::string::npos);
  }
  EXPECT_THROW(takeFromJson(nlohmann::json{{"format", "something else"}}), std::runtime_error);
}

// The studio saves takeToText (one line per frame, floats at their own digits): it reads back
// to the same numbers, and the reader refuses what would drive the avatar with NaN.
TEST(TakeFile, SavedTextReadsBackExactlyAndNonFiniteNumbersAreRefused) {
  testing::TakeFixture fx(4);
  const std::string text = takeToText(fx.take);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3 + long(fx.take.frames.size()));  // header, "frames", each frame, the close
  const Take back = takeFromJson(nlohmann::json::parse(text));
  ASSERT_EQ(back.frames.size(), fx.take.frames.size());
  for (size_t i = 0; i < back.frames.size(); ++i) {
    EXPECT_TRUE(back.frames[i].displacements == fx.take.frames[i].displacements) << "frame " << i;  // floats exact
    EXPECT_TRUE(back.frames[i].dv == fx.take.frames[i].dv) << "frame " << i;
  }
  nlohmann::json j = takeToJson(fx.take);
  j["frames"][1]["pose"]["q"] = {2, 0, 0, 0};
  EXPECT_NEAR(takeFromJson(j).frames[1].pose.rotation.w(), 1, 1e-12);  // normalised
  for (const nlohmann::json& q : {nlohmann::json{0, 0, 0, 0}, nlohmann::json{1e300, 1e300, 0, 0}}) {
    nlohmann::json bad = takeToJson(fx.take);
    bad["frames"][1]["pose"]["q"] = q;
    EXPECT_THROW(takeFromJson(bad), std::runtime_error) << q.dump();
  }
  nlohmann::json inf = takeToJson(fx.take);
  inf["frames"][2]["t"] = std::numeric_limits<double>::infinity();
  try {
    takeFromJson(inf);
    ADD_FAILURE() << "an infinite time was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("frame 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fc
