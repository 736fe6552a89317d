#include "app/cli/args.h"

namespace fc::cli {

Args::Args(const std::vector<std::string>& argv, const std::set<std::string>& valued,
           const std::set<std::string>& flags) {
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.'))) {
      std::string key = a, val;
      const auto eq = a.find('=');
      const bool inlineValue = a.rfind("--", 0) == 0 && eq != std::string::npos;
      if (inlineValue) {
        key = a.substr(0, eq);
        val = a.substr(eq + 1);
      }
      if (valued.count(key)) {
        if (!inlineValue) {
          if (i + 1 >= argv.size()) throw UsageError("option " + key + " needs a value");
          val = argv[++i];
        }
        values_[key] = val;
      } else if (key == "--help" || key == "-h" || flags.count(key)) {
        flags_.insert(key);
      } else {
        throw UsageError("unknown option " + key);
      }
    } else {
      positional_.push_back(a);
    }
  }
}

bool Args::has(const std::string& name) const { return flags_.count(name) || values_.count(name); }

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::valueOr(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

double Args::number(const std::string& name, double fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  try {
    size_t used = 0;
    double d = std::stod(*v, &used);
    if (used != v->size()) throw std::invalid_argument(*v);
    return d;
  } catch (const std::exception&) {
    throw UsageError("option " + name + " expects a number, got '" + *v + "'");
  }
}

}  // namespace fc::cli
