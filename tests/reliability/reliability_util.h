#pragma once
// Shared by the bad-input tests: a scratch folder per test, file writers, and the one
// question every test asks of the mesh loader ("which typed error, if any?").
#include "core/mesh/load_avatar_mesh.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

namespace fc::test {

// A fresh folder named after the running test, removed afterwards.
struct ScratchDir {
  std::filesystem::path path;
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name)
      if (c == '/') c = '_';
    path = std::filesystem::temp_directory_path() / ("fc_reliability_" + std::to_string(::getpid()) + "_" + name);
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::filesystem::path write(const std::string& name, const std::string& bytes) const {
    const auto p = path / name;
    std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
    return p;
  }
};

inline std::string readBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The MeshError code loadAvatarMesh throws for p, or nullopt when it loads. Any other
// exception propagates and fails the test: a typed error is the only acceptable refusal.
inline std::optional<MeshErrorCode> meshErrorOf(const std::filesystem::path& p) {
  try {
    loadAvatarMesh(p);
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find(p.filename().string()), std::string::npos) << "message must name the file";
    return e.code();
  }
  return std::nullopt;
}

}  // namespace fc::test
