// facecloner: the headless face of the core library (build rigs, detect, track, clone,
// benchmark). Each sub-command lives in its own cmd_<name>.cpp.
#include "app/cli/args.h"
#include "app/cli/command.h"

#include <algorithm>
#include <iostream>

namespace fc::cli {
std::map<std::string, Command>& commandRegistry() {
  static std::map<std::string, Command> registry;
  return registry;
}
}  // namespace fc::cli

namespace {

void printUsage(std::ostream& os) {
  os << "usage: facecloner <command> [options]\n"
        "       facecloner <command> --help\n\n"
        "Face Cloner Studio, headless: rigs, detection, head-pose tracking and expression cloning.\n\n"
        "commands:\n";
  for (const auto& [name, cmd] : fc::cli::commandRegistry()) os << "  " << name << std::string(name.size() < 10 ? 10 - name.size() : 1, ' ') << cmd.summary << "\n";
  os << "\noptions:\n  -h, --help    show this help\n  --version     print the version\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    printUsage(std::cerr);
    return fc::cli::kExitUsage;
  }
  if (args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
    printUsage(std::cout);
    return fc::cli::kExitOk;
  }
  if (args[0] == "--version") {
    std::cout << "facecloner " << FC_VERSION << "\n";
    return fc::cli::kExitOk;
  }
  auto& reg = fc::cli::commandRegistry();
  auto it = reg.find(args[0]);
  if (it == reg.end()) {
    std::cerr << "facecloner: unknown command '" << args[0] << "' (see facecloner --help)\n";
    return fc::cli::kExitUsage;
  }
  std::vector<std::string> rest(args.begin() + 1, args.end());
  try {
    // Anywhere on the line, not only first: `facecloner detect train --help` used to run the
    // training (and overwrite the shipped model files) instead of explaining it.
    if (std::find_if(rest.begin(), rest.end(), [](const std::string& a) { return a == "--help" || a == "-h"; }) !=
        rest.end()) {
      std::cout << it->second.usage;
      return fc::cli::kExitOk;
    }
    return it->second.run(rest);
  } catch (const fc::cli::UsageError& e) {
    std::cerr << "facecloner " << args[0] << ": " << e.what() << "\n\n" << it->second.usage;
    return fc::cli::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "facecloner " << args[0] << ": error: " << e.what() << "\n";
    return fc::cli::kExitFailure;
  }
}
