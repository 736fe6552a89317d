#include "core/synth/face_population.h"

#include <cstdlib>
#include <fstream>
#include <map>
#include <stdexcept>

#ifndef FC_SOURCE_POPULATION_DIR
#error "FC_SOURCE_POPULATION_DIR must be defined by the build"
#endif

namespace fc {
namespace {

// One CSV row: commas separate, a field in double quotes may hold commas ("" is a quote).
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

std::vector<PopulationFace> readPopulation(const std::filesystem::path& dir) {
  const auto file = dir / "population.csv";
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read the face population '" + file.string() + "'");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(file.string() + ": empty");
  std::map<std::string, size_t> col;
  const auto header = splitCsv(line);
  for (size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  for (const char* need : {"id", "person", "split"})
    if (!col.count(need)) throw std::runtime_error(file.string() + ": no '" + need + "' column");
  std::vector<PopulationFace> faces;
  int lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line[0] == '#') continue;
    const auto f = splitCsv(line);
    auto get = [&](const std::string& name) {
      const auto it = col.find(name);
      return it != col.end() && it->second < f.size() ? f[it->second] : std::string();
    };
    const std::string where = file.string() + ":" + std::to_string(lineNo);
    PopulationFace p;
    p.id = get("id");
    p.person = get("person");
    p.split = get("split");
    p.glasses = get("glasses");
    p.skinTone = get("skin_tone");
    p.expression = get("expression");
    if (p.id.empty() || p.person.empty()) throw std::runtime_error(where + ": empty id or person");
    if (p.split != "train" && p.split != "test")
      throw std::runtime_error(where + ": split must be train or test, got '" + p.split + "'");
    p.mesh = std::filesystem::absolute(dir / "faces" / p.id / (p.id + ".obj"));
    if (!std::filesystem::is_regular_file(p.mesh)) throw std::runtime_error(where + ": no mesh " + p.mesh.string());
    faces.push_back(std::move(p));
  }
  // The split is by person: a person on both sides would let a test face be tuned on.
  std::map<std::string, std::string> splitOf;
  for (const auto& p : faces) {
    const auto [it, fresh] = splitOf.emplace(p.person, p.split);
    if (!fresh && it->second != p.split)
      throw std::runtime_error(file.string() + ": person '" + p.person + "' is in both the train and test split");
  }
  return faces;
}

std::vector<PopulationFace> populationSplit(const std::vector<PopulationFace>& all, const std::string& split) {
  if (split != "train" && split != "test" && split != "all")
    throw std::invalid_argument("split must be train, test or all, got '" + split + "'");
  std::vector<PopulationFace> out;
  for (const auto& f : all)
    if (split == "all" || f.split == split) out.push_back(f);
  return out;
}

std::filesystem::path defaultPopulationDir() {
  if (const char* env = std::getenv("FC_POPULATION_DIR"); env && *env) return env;
  std::error_code ec;
  const std::filesystem::path dir = FC_SOURCE_POPULATION_DIR;
  return std::filesystem::is_regular_file(dir / "population.csv", ec) ? dir : std::filesystem::path();
}

}  // namespace fc
