#pragma once
// Minimal argument splitter for the sub-commands: `--key value`, `--flag`, `-o value`
// and positionals. Kept tiny on purpose: the commands validate their own values.

#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>
#include <map>

namespace fc::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  // `valued` lists the options that take a value (e.g. {"--out", "-o"}); every other
  // dash-word is a boolean flag. Unknown options are reported by unknownOptions().
  Args(const std::vector<std::string>& argv, const std::set<std::string>& valued,
       const std::set<std::string>& flags = {});

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  std::string valueOr(const std::string& name, const std::string& fallback) const;
  double number(const std::string& name, double fallback) const;  // throws UsageError if not a number
  bool help() const { return has("--help") || has("-h"); }

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

}  // namespace fc::cli
