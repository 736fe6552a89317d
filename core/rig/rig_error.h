#pragma once
// A rig problem that names the place it comes from: a JSON field path in a rig or landmarks
// file ("correspondences[3].vertex"), or a rig member when the rig was built in memory. The
// CLI prints what() ("rig.json: field 'correspondences[3].vertex': ..."); the studio can
// highlight field().

#include <stdexcept>
#include <string>

namespace fc {

class RigError : public std::runtime_error {
 public:
  RigError(std::string field, std::string message, std::string file = "");
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }
  const std::string& file() const { return file_; }
  // The same error, said about a file (for readers that parse JSON they did not open).
  RigError inFile(const std::string& file) const { return RigError(field_, message_, file); }

 private:
  std::string field_, message_, file_;
};

// The N×N RBF system of eq. 11 is too ill-conditioned to trust (e.g. two feature points on
// one vertex, or widths so large that the Gaussians are indistinguishable).
class RbfConditionError : public std::runtime_error {
 public:
  RbfConditionError(double conditionNumber, double limit);
  double conditionNumber() const { return cond_; }

 private:
  double cond_;
};

}  // namespace fc
