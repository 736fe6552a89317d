// `facecloner clone` interrupted (issue 9, "nothing lost"): stopped after N frames or killed
// with SIGKILL, it leaves only whole files (each mesh loads, no anim.json/anim.csv that look
// finished), and `--resume` then ends with files equal to an uninterrupted run's. A truncated
// video ends the run with an error, and the frames before the cut are written out.
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"

#include "tests/support/run_cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <thread>

extern char** environ;

namespace fc {
namespace {

namespace fs = std::filesystem;

const fs::path kMovie = fs::path(FC_TEST_DATA_DIR) / "external" / "kphotoalbum" / "movie.avi";

int run(const std::string& args, std::string* output = nullptr) {
  const test::CliRun r = test::runCli(FC_FACECLONER_EXE, args);
  if (output) *output = r.output;
  return r.code;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

nlohmann::json readJson(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }

// Every file under dir/meshes, by name.
std::map<std::string, std::string> meshFiles(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::directory_iterator(dir / "meshes")) m[e.path().filename().string()] = slurp(e.path());
  return m;
}

// anim.json's frames without their timings (wall-clock, differ between any two runs).
nlohmann::json framesWithoutTimings(const fs::path& dir) {
  nlohmann::json frames = readJson(dir / "anim.json").at("frames");
  for (auto& f : frames) f.erase("timing_ms");
  return frames;
}

// anim.csv without its latency column (wall-clock too).
std::vector<std::string> csvWithoutLatency(const fs::path& dir) {
  std::ifstream in(dir / "anim.csv");
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    std::string row;
    for (size_t i = 0; i < cells.size(); ++i)
      if (i != 14) row += cells[i] + ",";  // column 14: latency_ms
    rows.push_back(row);
  }
  return rows;
}

class CloneCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kMovie)) GTEST_SKIP() << "no " << kMovie << " (scripts/fetch-test-data.sh tests/data/external)";
    root_ = fs::temp_directory_path() / ("fc_clone_cli_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string cloneArgs(const fs::path& out) const {
    return "clone " + kMovie.string() + " --out " + out.string() + " --meshes obj";
  }
  // The uninterrupted run every interrupted one is compared with.
  fs::path reference() {
    const fs::path ref = root_ / "ref";
    std::string log;
    EXPECT_EQ(run(cloneArgs(ref), &log), 0) << log;
    return ref;
  }
  void expectSameOutput(const fs::path& a, const fs::path& b) {
    const auto ma = meshFiles(a), mb = meshFiles(b);
    ASSERT_EQ(ma.size(), mb.size());
    for (const auto& [name, bytes] : ma) {
      ASSERT_TRUE(mb.count(name)) << name;
      EXPECT_TRUE(bytes == mb.at(name)) << name << " differs";
    }
    EXPECT_EQ(framesWithoutTimings(a), framesWithoutTimings(b));
    EXPECT_EQ(csvWithoutLatency(a), csvWithoutLatency(b));
    EXPECT_TRUE(readJson(b / "progress.json").at("finished").get<bool>());
  }
  // What an interrupted run may leave: whole meshes, the manifest, and a .partial CSV.
  void expectOnlyCompleteFiles(const fs::path& dir, long* complete) {
    EXPECT_FALSE(fs::exists(dir / "anim.json"));
    EXPECT_FALSE(fs::exists(dir / "anim.csv"));
    const nlohmann::json p = readJson(dir / "progress.json");
    EXPECT_FALSE(p.at("finished").get<bool>());
    *complete = p.at("complete_frames").get<long>();
    long meshes = 0;
    for (const auto& e : fs::directory_iterator(dir / "meshes")) {
      const std::string name = e.path().filename().string();
      if (name.rfind("frame_", 0) != 0) continue;  // a killed write's temporary is not a frame
      ++meshes;
      EXPECT_NO_THROW(loadAvatarMesh(e.path())) << name << " is not a whole mesh";
    }
    // The manifest is written after the mesh: at most one frame on disk it does not count yet.
    EXPECT_GE(meshes, *complete);
    EXPECT_LE(meshes, *complete + 1);
  }
  fs::path root_;
};

TEST_F(CloneCli, StoppedRunLeavesCompleteFilesAndResumesToTheUninterruptedResult) {
  const fs::path ref = reference();
  const fs::path out = root_ / "stopped";
  std::string log;
  EXPECT_EQ(run(cloneArgs(out) + " --stop-after 25", &log), 1) << log;
  EXPECT_NE(log.find("--resume"), std::string::npos) << log;
  long complete = 0;
  expectOnlyCompleteFiles(out, &complete);
  EXPECT_EQ(complete, 25);
  EXPECT_TRUE(fs::exists(out / "anim.csv.partial"));
  ASSERT_EQ(run(cloneArgs(out) + " --resume", &log), 0) << log;
  EXPECT_FALSE(fs::exists(out / "anim.csv.partial"));
  expectSameOutput(ref, out);
  // Resuming a finished run changes nothing.
  const auto before = meshFiles(out);
  EXPECT_EQ(run(cloneArgs(out) + " --resume", &log), 0) << log;
  EXPECT_NE(log.find("already complete"), std::string::npos) << log;
  EXPECT_TRUE(before == meshFiles(out));
}

TEST_F(CloneCli, KilledRunLeavesCompleteFilesAndResumesToTheUninterruptedResult) {
  const fs::path ref = reference();
  const fs::path out = root_ / "killed";
  // SIGKILL (no handler can run) once the manifest counts a few frames.
  const std::string exe = FC_FACECLONER_EXE, movie = kMovie.string(), dir = out.string();
  std::vector<std::string> args{exe, "clone", movie, "--out", dir, "--meshes", "obj"};
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  bool killed = false;
  for (int i = 0; i < 120000 && !killed; ++i) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) break;  // finished before we could kill it
    std::error_code ec;
    if (fs::exists(out / "progress.json", ec)) {
      try {
        if (readJson(out / "progress.json").at("complete_frames").get<long>() >= 8) {
          ::kill(pid, SIGKILL);
          waitpid(pid, &status, 0);
          killed = WIFSIGNALED(status);
        }
      } catch (const std::exception&) {
        // Never a torn manifest (it is renamed into place); a parse error here is a finding.
        ADD_FAILURE() << "progress.json could not be read while the run was going";
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (!killed) GTEST_SKIP() << "the run finished before it could be killed";
  long complete = 0;
  expectOnlyCompleteFiles(out, &complete);
  EXPECT_GE(complete, 8);
  EXPECT_LT(complete, 68);
  std::string log;
  ASSERT_EQ(run("clone " + movie + " --out " + dir + " --meshes obj --resume", &log), 0) << log;
  expectSameOutput(ref, out);
}

TEST_F(CloneCli, ResumeWithOtherOptionsOrNothingToResumeIsRefused) {
  const fs::path out = root_ / "stopped";
  std::string log;
  EXPECT_EQ(run(cloneArgs(out) + " --resume", &log), 2) << log;
  EXPECT_NE(log.find("progress.json"), std::string::npos) << log;
  EXPECT_EQ(run(cloneArgs(out) + " --stop-after 5", &log), 1) << log;
  EXPECT_EQ(run(cloneArgs(out) + " --gain 2 --resume", &log), 2) << log;
  EXPECT_NE(log.find("options differ"), std::string::npos) << log;
  EXPECT_EQ(readJson(out / "progress.json").at("complete_frames").get<long>(), 5) << "a refused resume touches nothing";
}

// The options name the video and the rig; a resume must also find them unchanged, or the
// frames already on disk (made from the old ones) would be continued from different input.
TEST_F(CloneCli, ResumeAfterTheVideoOrTheRigChangedIsRefused) {
  const fs::path movie = root_ / "movie.avi";
  fs::copy_file(kMovie, movie);
  const fs::path rig = root_ / "face.rig.json";
  std::string log;
  ASSERT_EQ(run("rig init " + builtinAvatarPath().string() + " -o " + rig.string(), &log), 0) << log;
  const fs::path out = root_ / "stopped";
  const std::string args = "clone " + movie.string() + " --out " + out.string() + " --meshes obj --rig " + rig.string();
  EXPECT_EQ(run(args + " --stop-after 5", &log), 1) << log;
  const nlohmann::json inputs = readJson(out / "progress.json").at("inputs");
  EXPECT_TRUE(inputs.contains("source") && inputs.contains("rig") && inputs.contains("rig mesh")) << inputs.dump();

  // The video re-written under its name: same size, other bytes near the start.
  std::string bytes;
  {
    std::ifstream in(movie, std::ios::binary);
    bytes.assign((std::istreambuf_iterator<char>(in)), {});
  }
  const std::string original = bytes;
  bytes[bytes.size() / 3] ^= 0x20;
  std::ofstream(movie, std::ios::binary) << bytes;
  EXPECT_EQ(run(args + " --resume", &log), 2) << log;
  EXPECT_NE(log.find("source " + movie.string() + " changed"), std::string::npos) << log;
  EXPECT_EQ(readJson(out / "progress.json").at("complete_frames").get<long>(), 5) << "a refused resume touches nothing";

  // The video back, its time too; then the rig edited (one width changed, same size or not).
  std::ofstream(movie, std::ios::binary) << original;
  fs::last_write_time(movie, fs::last_write_time(movie) - std::chrono::hours(1));  // a change of time alone counts too
  EXPECT_EQ(run(args + " --resume", &log), 2) << log;
  EXPECT_NE(log.find("changed"), std::string::npos) << log;
  EXPECT_EQ(run(args + " --stop-after 5", &log), 1) << log;  // a fresh run over the restored video
  std::string rigText;
  {
    std::ifstream in(rig);
    rigText.assign((std::istreambuf_iterator<char>(in)), {});
  }
  const size_t sigma = rigText.find("\"sigma\"");
  ASSERT_NE(sigma, std::string::npos);
  const size_t digit = rigText.find_first_of("123456789", sigma);
  rigText[digit] = rigText[digit] == '9' ? '8' : char(rigText[digit] + 1);
  std::ofstream(rig) << rigText;
  EXPECT_EQ(run(args + " --resume", &log), 2) << log;
  EXPECT_NE(log.find("rig " + rig.string() + " changed"), std::string::npos) << log;
}

TEST_F(CloneCli, TruncatedVideoEndsWithAnErrorAndTheFramesBeforeTheCut) {
  const std::string bytes = slurp(kMovie);
  const fs::path cut = root_ / "cut.avi";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const fs::path out = root_ / "cut";
  std::string log;
  EXPECT_EQ(run("clone " + cut.string() + " --out " + out.string() + " --meshes obj", &log), 1) << log;
  EXPECT_NE(log.find("truncated"), std::string::npos) << log;
  const nlohmann::json anim = readJson(out / "anim.json");
  EXPECT_NE(anim.at("summary").at("error").get<std::string>().find("truncated"), std::string::npos);
  const long frames = anim.at("summary").at("frames").get<long>();
  EXPECT_GT(frames, 5);
  EXPECT_LT(frames, 68);
  EXPECT_EQ(long(anim.at("frames").size()), frames);
  EXPECT_EQ(long(meshFiles(out).size()), frames);
  EXPECT_EQ(long(csvWithoutLatency(out).size()), frames + 1);  // + header
  const nlohmann::json p = readJson(out / "progress.json");
  EXPECT_TRUE(p.at("finished").get<bool>());
  EXPECT_NE(p.at("error").get<std::string>().find("truncated"), std::string::npos);
}

// `facecloner bench --repeats R`: each pipeline is run R times, every run's figures are kept,
// and the best CPU time per frame is the least of theirs (the figure docs/cloning.md quotes).
TEST(BenchCli, RepeatsKeepEveryRunAndTheLeastCpuTime) {
  std::string log;
  const int code = run("bench --frames 30 --repeats 2 --big-rig-levels 1", &log);
  if (log.find("built without the VTK renderer") != std::string::npos) GTEST_SKIP() << "no fc_render";
  ASSERT_EQ(code, 0) << log;
  // The JSON starts a line, after any warnings of the renderer's libraries (stderr shares the pipe).
  size_t start = std::string::npos;
  if (log.rfind('{', 0) == 0)
    start = 0;
  else if (const size_t nl = log.find("\n{"); nl != std::string::npos)
    start = nl + 1;
  ASSERT_NE(start, std::string::npos) << log;
  const nlohmann::json j = nlohmann::json::parse(log.substr(start));
  for (const char* rig : {"pipeline_default_rig", "pipeline_big_rig"}) {
    const nlohmann::json& p = j.at(rig);
    ASSERT_EQ(p.at("runs").size(), 2u) << rig;
    double least = 1e9;
    for (const auto& r : p.at("runs")) {
      EXPECT_GE(r.at("frames").get<int>(), 30) << rig;
      EXPECT_GT(r.at("frames_tracking").get<int>(), 0) << rig;
      least = std::min(least, r.at("cpu_ms_per_frame").get<double>());
    }
    EXPECT_GT(least, 0) << rig;
    EXPECT_DOUBLE_EQ(p.at("best_cpu_ms_per_frame").get<double>(), least) << rig;
    EXPECT_NEAR(p.at("best_fps_per_cpu_core").get<double>(), 1000.0 / least, 1e-6) << rig;
  }
}

}  // namespace
}  // namespace fc
