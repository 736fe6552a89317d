#pragma once
// The face population for development (issue 16): real people's faces lifted from photos as
// 468-vertex MediaPipe-topology meshes (tests/data/population/, made by
// scripts/population/make_population.mjs), split by person into training faces (every
// parameter is chosen on these) and test faces (measured only). The split is the `split`
// column of population.csv; this reader is the one place that interprets it.

#include <filesystem>
#include <string>
#include <vector>

namespace fc {

struct PopulationFace {
  std::string id;       // folder and file stem: faces/<id>/<id>.obj
  std::string person;   // one person is never on both sides of the split
  std::string split;    // "train" | "test"
  std::string glasses, skinTone, expression;  // as population.csv records them
  std::filesystem::path mesh;  // absolute path of the OBJ
};

// Reads <dir>/population.csv. Throws std::runtime_error with the file and line on a missing
// file, a missing column, an unknown split or a face whose mesh is absent.
std::vector<PopulationFace> readPopulation(const std::filesystem::path& dir);

// The faces of one split ("train", "test" or "all"), in file order.
std::vector<PopulationFace> populationSplit(const std::vector<PopulationFace>& all, const std::string& split);

// The population folder of the source tree (FC_SOURCE_DIR/tests/data/population) when it
// exists, else empty: the default of the commands that evaluate on it.
std::filesystem::path defaultPopulationDir();

}  // namespace fc
