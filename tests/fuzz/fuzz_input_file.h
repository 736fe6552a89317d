#pragma once
// The readers under test take a path, so each fuzz input goes through a file: one per
// process and target (parallel jobs, -jobs=N, must not overwrite each other's input), named
// with the extension that chooses the reader.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace fc::fuzz {

inline std::filesystem::path writeInput(const std::uint8_t* data, std::size_t size, const std::string& ext) {
  static const auto p = std::filesystem::temp_directory_path() / ("fc_fuzz_" + std::to_string(::getpid()) + ext);
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return p;
}

// A broken contract: libFuzzer reports the abort as a crash and keeps the input.
[[noreturn]] inline void violated(const char* reader, const std::string& what) {
  std::fprintf(stderr, "%s contract violated: %s\n", reader, what.c_str());
  std::abort();
}

}  // namespace fc::fuzz
