// The face population and its split: the committed population has the people the issue asks
// for, split by person; the reader refuses a population that would let a test face be tuned on.
#include "core/synth/face_population.h"

#include "core/mesh/load_avatar_mesh.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>

#include <unistd.h>

namespace fc {
namespace {

TEST(FacePopulation, TheCommittedPopulationHasTwentyPeopleSplitByPerson) {
  const auto dir = defaultPopulationDir();
  ASSERT_FALSE(dir.empty()) << "tests/data/population/population.csv is missing";
  const auto all = readPopulation(dir);
  std::set<std::string> people, train, test;
  for (const auto& f : all) {
    people.insert(f.person);
    (f.split == "train" ? train : test).insert(f.person);
  }
  EXPECT_GE(people.size(), 20u);
  EXPECT_GE(train.size(), 8u);
  EXPECT_GE(test.size(), 6u);
  EXPECT_EQ(populationSplit(all, "train").size() + populationSplit(all, "test").size(), all.size());
  // Every face loads as a 468-vertex textured MediaPipe-topology mesh.
  for (const auto& f : all) {
    const AvatarMesh m = loadAvatarMesh(f.mesh);
    EXPECT_EQ(m.vertexCount(), 468) << f.id;
    EXPECT_TRUE(m.hasTexCoords && !m.texturePath.empty()) << f.id;
  }
}

class TempPopulation : public ::testing::Test {
 protected:
  // One folder per process (ctest -j runs the fixture's tests in parallel processes).
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("fc_population_test-" + std::to_string(::getpid()));
  void SetUp() override {
    std::filesystem::remove_all(dir);
    for (const char* id : {"a1", "a2", "b1"}) {
      std::filesystem::create_directories(dir / "faces" / id);
      std::ofstream(dir / "faces" / id / (std::string(id) + ".obj")) << "v 0 0 0\n";
    }
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  void write(const std::string& text) { std::ofstream(dir / "population.csv") << text; }
};

TEST_F(TempPopulation, ReadsColumnsByNameWithQuotedCommas) {
  write("split,id,notes,person\ntrain,a1,\"smiles, glasses\",anna\ntest,b1,,bob\n");
  const auto faces = readPopulation(dir);
  ASSERT_EQ(faces.size(), 2u);
  EXPECT_EQ(faces[0].person, "anna");
  EXPECT_EQ(faces[1].split, "test");
  EXPECT_EQ(populationSplit(faces, "test").size(), 1u);
  EXPECT_THROW(populationSplit(faces, "dev"), std::invalid_argument);
}

TEST_F(TempPopulation, RefusesAPersonOnBothSidesAndMissingMeshes) {
  write("id,person,split\na1,anna,train\na2,anna,test\n");
  EXPECT_THROW(readPopulation(dir), std::runtime_error);
  write("id,person,split\nzz,zed,train\n");
  EXPECT_THROW(readPopulation(dir), std::runtime_error);
  write("id,person,split\na1,anna,dev\n");
  EXPECT_THROW(readPopulation(dir), std::runtime_error);
  write("id,split\na1,train\n");
  EXPECT_THROW(readPopulation(dir), std::runtime_error);
}

}  // namespace
}  // namespace fc
