#pragma once
// Where tests/detect finds its real images. The astronaut photo is in the repo; the dlib
// faces and the kphotoalbum demo are fetched by scripts/fetch-test-data.sh into
// tests/data/external (CI always runs it). Tests needing them skip, saying so, if absent.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace fc::test {

inline std::filesystem::path externalDir() { return std::filesystem::path(FC_TEST_DATA_DIR) / "external"; }
inline std::filesystem::path dlibDir() { return externalDir() / "dlib_faces"; }
inline std::filesystem::path kphotoalbumDir() { return externalDir() / "kphotoalbum"; }
inline std::filesystem::path astronautPhoto() {
  return std::filesystem::path(FC_SOURCE_RESOURCE_DIR) / "avatars/astronaut_face/astronaut.png";
}

}  // namespace fc::test

#define FC_REQUIRE_FILE(path)                                                                   \
  do {                                                                                          \
    if (!std::filesystem::exists(path))                                                         \
      GTEST_SKIP() << "missing " << (path) << ": run scripts/fetch-test-data.sh to fetch it";   \
  } while (0)
