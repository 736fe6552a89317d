#include "core/track/shading_field.h"

#include "core/track/robust_weights.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include <algorithm>

namespace fc {
namespace {
// RegistrationOptions' defaults (tukeyC, sigmaFloor): the field's refits weigh residuals as the
// registration does.
constexpr double kTukeyC = 4.685;
constexpr double kSigmaFloorGrey = 2.0;
}  // namespace

std::vector<float> fitShadingField(const std::vector<float>& frame, const std::vector<float>& templ,
                                   const std::vector<Eigen::Vector3f>& normals,
                                   const std::vector<float>& weight, const ShadingFieldOptions& opt) {
  const size_t n = frame.size();
  std::vector<float> field(n, 1.0f);
  const int nb = opt.basis;
  if (nb != 3 && nb != 4) return field;
  auto basisAt = [&](size_t k, int j) -> double {
    return j == 0 ? 1.0 : double(normals[k][j - 1]);
  };
  // Unknowns: the field's nb coefficients (each multiplies templ_k · basis_j). No offset: the
  // fit goes through the origin, so it rests on the face's mean brightness, which a frame that
  // is still misaligned by a few pixels (or blurred, at a coarse level) keeps; with a free
  // offset the gain shrank toward 0 there and the field's slope came out twice too steep.
  const int m = nb;
  // At most 4 × 4, held on the stack (the registration fits one per Gauss–Newton iteration).
  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4>;
  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 4, 1>;
  // Robust in itself (a few Tukey-reweighted passes on the fit's own residual): at the start of
  // each pyramid level the registration's weights are all 1, and an opening mouth's dark
  // cavity or a hand then tilted the field along ny / nx, which is what a nod / a turn looks
  // like, and biased the pose (test face voc001009_woman, expressions under head motion:
  // false δv 1.2 → 1.8 % IOD with a plain fit).
  std::vector<double> robust(opt.robustPasses > 0 ? n : 0, 1.0);  // empty: every sample 1
  const auto robustAt = [&robust](size_t k) { return robust.empty() ? 1.0 : robust[k]; };
  Vec c;
  double sw = 0;
  for (int pass = 0; pass < opt.robustPasses + 1; ++pass) {
    Mat A = Mat::Zero(m, m);
    Vec b = Vec::Zero(m);
    Vec row(m);
    sw = 0;
    for (size_t k = 0; k < n; ++k) {
      const double w = (weight.empty() ? 1.0 : double(weight[k])) * robustAt(k);
      if (w <= 0) continue;
      sw += w;
      for (int j = 0; j < nb; ++j) row[j] = double(templ[k]) * basisAt(k, j);
      A.noalias() += w * row * row.transpose();
      b.noalias() += w * double(frame[k]) * row;
    }
    if (sw < opt.minSamples) return field;
    // A small ridge toward "no variation" keeps a near-degenerate basis (a template seen from
    // one side only, where nx hardly varies) from swinging the field.
    const double ridge = 1e-6 * A.diagonal().maxCoeff();
    for (int j = 1; j < nb; ++j) A(j, j) += ridge;
    c = A.ldlt().solve(b);
    if (!c.allFinite()) return field;
    if (pass == opt.robustPasses) break;
    // Tukey weights on the fit's residual, scaled by its MAD over the weighted samples: the
    // registration's own rule and constants (robust_weights.h, RegistrationOptions).
    std::vector<float> e;
    e.reserve(n);
    std::vector<double> res(n, 0.0);
    for (size_t k = 0; k < n; ++k) {
      double g = 0;
      for (int j = 0; j < nb; ++j) g += c[j] * basisAt(k, j);
      res[k] = double(frame[k]) - g * double(templ[k]);
      if ((weight.empty() ? 1.0 : double(weight[k])) > 0) e.push_back(float(res[k]));
    }
    if (e.empty()) break;
    const double cut = kTukeyC * robustScale(e, kSigmaFloorGrey);
    for (size_t k = 0; k < n; ++k) robust[k] = tukeyWeight(res[k], cut);
  }
  double mean = 0;
  for (size_t k = 0; k < n; ++k) {
    double g = 0;
    for (int j = 0; j < nb; ++j) g += c[j] * basisAt(k, j);
    field[k] = float(g);
    const double w = (weight.empty() ? 1.0 : double(weight[k])) * robustAt(k);
    if (w > 0) mean += w * g;
  }
  mean /= sw;
  if (!(mean > 1e-6)) return std::vector<float>(n, 1.0f);
  const float lo = float(opt.minField), hi = float(1.0 / opt.minField);
  for (float& g : field) g = std::clamp(float(g / mean), lo, hi);
  return field;
}

}  // namespace fc
