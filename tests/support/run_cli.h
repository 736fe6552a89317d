#pragma once
// Runs a command-line program for the CLI tests and captures what it prints (stdout and
// stderr together) and its exit code; -1 when it could not be started or did not exit.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace fc::test {

struct CliRun {
  int code = -1;
  std::string output;
};

inline CliRun runCli(const std::string& exe, const std::string& args) {
  const std::string cmd = "'" + exe + "' " + args + " 2>&1";
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace fc::test
