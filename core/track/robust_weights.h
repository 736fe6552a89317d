#pragma once
// Iteratively re-weighted least squares weights (Xiao, Kanade & Cohn 2002): pixels whose
// residual is far beyond the typical one (occluders, specularities, background) get little
// or no say in the Gauss–Newton step.

#include <vector>

namespace fc {

// Robust scale of residuals: 1.4826 · median(|r|) (the MAD, consistent with the standard
// deviation for Gaussian noise), never below `floor` so a perfect match does not make
// every interpolation error an outlier.
double robustScale(const std::vector<float>& residuals, double floor);

// Tukey's biweight: (1 − (r/c)²)² inside |r| < c, 0 outside. Tukey (not Huber) because an
// occluder must get weight 0, not merely less.
inline double tukeyWeight(double r, double c) {
  if (r >= c || r <= -c) return 0;
  const double q = 1 - (r / c) * (r / c);
  return q * q;
}

}  // namespace fc
