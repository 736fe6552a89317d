#pragma once
// The `facecloner` command line: one file per sub-command (cmd_<name>.cpp), each
// registering itself here at static-initialisation time, so adding a command never
// touches main.cpp. Exit codes follow Unix habit: 0 success, 1 failure, 2 bad usage.

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace fc::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

struct Command {
  std::string name;
  std::string summary;  // one line for `facecloner --help`
  std::string usage;    // full text for `facecloner <name> --help`
  std::function<int(const std::vector<std::string>& args)> run;  // args after the name
};

std::map<std::string, Command>& commandRegistry();

struct RegisterCommand {
  explicit RegisterCommand(Command c) { commandRegistry()[c.name] = std::move(c); }
};

}  // namespace fc::cli
