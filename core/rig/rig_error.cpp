#include "core/rig/rig_error.h"

#include <sstream>

namespace fc {
namespace {

std::string rigMessage(const std::string& field, const std::string& message, const std::string& file) {
  std::string s = file.empty() ? "" : file + ": ";
  if (!field.empty()) s += "field '" + field + "': ";
  return s + message;
}

std::string conditionMessage(double cond, double limit) {
  std::ostringstream os;
  os << "RBF system is ill-conditioned (condition number " << cond << " > limit " << limit
     << "): feature points too close together or widths too large";
  return os.str();
}

}  // namespace

RigError::RigError(std::string field, std::string message, std::string file)
    : std::runtime_error(rigMessage(field, message, file)),
      field_(std::move(field)),
      message_(std::move(message)),
      file_(std::move(file)) {}

RbfConditionError::RbfConditionError(double cond, double limit)
    : std::runtime_error(conditionMessage(cond, limit)), cond_(cond) {}

}  // namespace fc
