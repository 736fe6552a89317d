#include "core/track/robust_weights.h"

#include <algorithm>
#include <cmath>

namespace fc {

double robustScale(const std::vector<float>& residuals, double floor) {
  if (residuals.empty()) return floor;
  // Reused: called twice per Gauss–Newton iteration, and the allocation showed in the profile.
  thread_local std::vector<float> a;
  a.resize(residuals.size());
  std::transform(residuals.begin(), residuals.end(), a.begin(), [](float r) { return std::abs(r); });
  auto mid = a.begin() + a.size() / 2;
  std::nth_element(a.begin(), mid, a.end());
  return std::max(floor, 1.4826 * double(*mid));
}

}  // namespace fc
