#include "tests/rig/width_experiment.h"

#include "core/features/feature_points.h"
#include "core/rig/cluster_vertices.h"
#include "core/rig/compute_widths.h"
#include "core/rig/rbf_deformer.h"
#include "core/rig/rig_error.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace fc::experiment {
namespace {

RbfBasis basisFrom(const Positions& rest, const std::vector<int>& centres, const std::vector<ClusterWidth>& w) {
  RbfBasis b;
  b.centres.resize(Eigen::Index(centres.size()), 3);
  bool metric = false;
  for (size_t i = 0; i < centres.size(); ++i) {
    b.centres.row(Eigen::Index(i)) = rest.row(centres[i]);
    b.sigma.push_back(w[i].sigma);
    metric = metric || !w[i].metric.isIdentity(0);
  }
  if (metric)
    for (const auto& wi : w) b.metric.push_back(wi.metric);
  return b;
}

bool isUnitless(WidthRule r) { return r == WidthRule::Mahalanobis || r == WidthRule::MahalanobisAnisotropic; }

}  // namespace

double fig2Curve(const Fig2Options& o, double x) {
  return o.amplitude * o.length * std::sin(2.0 * M_PI * x / o.length);
}

Fig2Trial makeFig2Trial(const Fig2Options& o, std::uint64_t trialSeed) {
  std::mt19937_64 rng(trialSeed);
  std::uniform_real_distribution<double> u(0.0, o.length);
  Fig2Trial t;
  t.rest = Positions::Zero(o.points, 3);
  for (int i = 0; i < o.points; ++i) t.rest(i, 0) = u(rng);
  std::vector<int> idx(size_t(o.points));
  for (int i = 0; i < o.points; ++i) idx[size_t(i)] = i;
  std::shuffle(idx.begin(), idx.end(), rng);
  t.centres.assign(idx.begin(), idx.begin() + o.centres);
  std::sort(t.centres.begin(), t.centres.end(), [&](int a, int b) { return t.rest(a, 0) < t.rest(b, 0); });
  Positions seeds(o.centres, 3);
  for (int k = 0; k < o.centres; ++k) seeds.row(k) = t.rest.row(t.centres[size_t(k)]);
  KMeansOptions km;
  km.pinCentres = o.pinCentres;
  km.seed = trialSeed;
  t.labels = clusterVertices(t.rest, seeds, km).labels;
  return t;
}

Fig2Result runFig2Trial(const Fig2Options& o, const Fig2Trial& t, WidthRule rule) {
  Fig2Result r;
  WidthOptions wo;
  wo.constantSigma = o.constantSigma * o.length;
  r.widths = computeWidths(rule, t.rest, t.centres, t.labels, wo);
  FeatureDisplacements d = FeatureDisplacements::Zero(Eigen::Index(t.centres.size()), 3);
  for (size_t k = 0; k < t.centres.size(); ++k) d(Eigen::Index(k), 1) = fig2Curve(o, t.rest(t.centres[k], 0));
  RbfOptions ro;
  ro.polynomialDegree = o.polynomialDegree;
  try {
    const RbfDeformer def(t.rest, basisFrom(t.rest, t.centres, r.widths), ro);
    r.moved = t.rest + def.displacementAt(t.rest, d);
  } catch (const RbfConditionError&) {
    r.illConditioned = true;
  }
  return r;
}

std::vector<RuleScore> runFig2(const Fig2Options& o, const std::vector<WidthRule>& rules) {
  std::vector<RuleScore> scores;
  for (WidthRule rule : rules) scores.push_back({rule});
  std::vector<double> sBetween(rules.size()), sGap(rules.size()), sAll(rules.size());
  std::vector<long> nBetween(rules.size()), nGap(rules.size()), nAll(rules.size());
  std::vector<std::vector<double>> perTrial(rules.size());
  for (int trial = 0; trial < o.trials; ++trial) {
    const Fig2Trial t = makeFig2Trial(o, o.seed + std::uint64_t(trial) * 7919u);
    const double lo = t.rest(t.centres.front(), 0), hi = t.rest(t.centres.back(), 0);
    const double g4 = t.rest(t.centres[3], 0), g5 = t.rest(t.centres[4], 0);
    std::vector<bool> isCentre(size_t(o.points), false);
    for (int c : t.centres) isCentre[size_t(c)] = true;
    for (size_t r = 0; r < rules.size(); ++r) {
      const Fig2Result res = runFig2Trial(o, t, rules[r]);
      RuleScore& s = scores[r];
      ++s.trials;
      double ms = 0;
      for (const auto& w : res.widths) ms += w.sigma;
      s.meanSigma += ms / double(res.widths.size()) / (isUnitless(rules[r]) ? 1.0 : o.length);
      if (res.illConditioned) {
        ++s.illConditioned;
        continue;
      }
      double trialSum = 0;
      long trialN = 0;
      for (int i = 0; i < o.points; ++i) {
        if (isCentre[size_t(i)]) continue;
        const double x = t.rest(i, 0);
        const Eigen::RowVector3d want(x, fig2Curve(o, x), 0.0);
        const double e2 = (res.moved.row(i) - want).squaredNorm() / (o.length * o.length);
        sAll[r] += e2;
        ++nAll[r];
        if (x >= lo && x <= hi) {
          sBetween[r] += e2;
          ++nBetween[r];
          trialSum += e2;
          ++trialN;
        }
        if (x > g4 && x < g5) {
          sGap[r] += e2;
          ++nGap[r];
        }
      }
      if (trialN) perTrial[r].push_back(std::sqrt(trialSum / double(trialN)));
    }
  }
  for (size_t r = 0; r < rules.size(); ++r) {
    auto rms = [](double s, long n) { return n ? std::sqrt(s / double(n)) : NAN; };
    scores[r].rmsBetween = rms(sBetween[r], nBetween[r]);
    scores[r].rmsGap45 = rms(sGap[r], nGap[r]);
    scores[r].rmsAll = rms(sAll[r], nAll[r]);
    scores[r].meanSigma /= std::max(1, scores[r].trials);
    auto& v = perTrial[r];
    if (!v.empty()) {
      std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
      scores[r].medianBetween = v[v.size() / 2];
    } else {
      scores[r].medianBetween = NAN;
    }
  }
  return scores;
}

double tuneConstantFig2(Fig2Options o, int tuningTrials) {
  o.trials = tuningTrials;
  o.seed = o.seed ^ 0x5eed5eedULL;  // tuning seeds differ from the evaluation seeds
  double best = 0, bestErr = INFINITY;
  for (double s = 0.02; s <= 0.6001; s += 0.01) {
    o.constantSigma = s;
    const double e = runFig2(o, {WidthRule::Constant})[0].rmsBetween;
    if (std::isfinite(e) && e < bestErr) {
      bestErr = e;
      best = s;
    }
  }
  return best;
}

Positions smileDisplacement(const Positions& rest, const std::vector<Correspondence>& corr, const SmileTarget& s) {
  auto vertexOf = [&](const char* name) -> Eigen::RowVector3d {
    const int f = *findFeaturePoint(name);
    for (const auto& c : corr)
      if (c.feature == f) return rest.row(c.vertex);
    throw RigError("correspondences", std::string("smile target needs ") + name);
  };
  const Eigen::RowVector3d right = vertexOf("mouth_corner_right"), left = vertexOf("mouth_corner_left");
  const Eigen::RowVector3d upper = vertexOf("upper_lip_outer_mid"), lower = vertexOf("lower_lip_outer_mid");
  // Right is −X in the avatar frame, so "out" is −x for the right corner.
  const Eigen::RowVector3d dRight(-s.spread, s.lift, -s.back), dLeft(s.spread, s.lift, -s.back);
  const Eigen::RowVector3d dUpper(0, 0.4 * s.lift, -0.3 * s.back), dLower(0, 0.25 * s.lift, -0.3 * s.back);
  auto fall = [&](const Eigen::RowVector3d& x, const Eigen::RowVector3d& c, double radius) {
    const double q = (x - c).norm() / radius;
    return q >= 1 ? 0.0 : std::pow(1 - q, 4) * (4 * q + 1);  // Wendland C2
  };
  Positions d(rest.rows(), 3);
  for (int i = 0; i < rest.rows(); ++i) {
    const Eigen::RowVector3d x = rest.row(i);
    d.row(i) = fall(x, right, s.radius) * dRight + fall(x, left, s.radius) * dLeft +
               fall(x, upper, 0.7 * s.radius) * dUpper + fall(x, lower, 0.7 * s.radius) * dLower;
  }
  return d;
}

namespace {
double wendland(const Eigen::RowVector3d& x, const Eigen::RowVector3d& c, double radius) {
  const double q = (x - c).norm() / radius;
  return q >= 1 ? 0.0 : std::pow(1 - q, 4) * (4 * q + 1);
}
Eigen::RowVector3d featurePosition(const Positions& rest, const std::vector<Correspondence>& corr, const char* name) {
  const int f = *findFeaturePoint(name);
  for (const auto& c : corr)
    if (c.feature == f) return rest.row(c.vertex);
  throw RigError("correspondences", std::string("face target needs ") + name);
}
Positions faceTarget(const Positions& rest, const std::vector<Correspondence>& corr, FaceTarget t, double scale) {
  if (t == FaceTarget::BrowRaise) return browRaiseDisplacement(rest, corr, scale);
  SmileTarget s;
  s.radius *= scale;
  s.lift *= scale;
  s.spread *= scale;
  s.back *= scale;
  return smileDisplacement(rest, corr, s);
}
}  // namespace

Positions browRaiseDisplacement(const Positions& rest, const std::vector<Correspondence>& corr, double scale) {
  const char* names[] = {"eyebrow_outer_right", "eyebrow_inner_right", "eyebrow_inner_left", "eyebrow_outer_left"};
  const double lift[] = {3.0, 5.0, 5.0, 3.0};
  Positions d = Positions::Zero(rest.rows(), 3);
  for (int b = 0; b < 4; ++b) {
    const Eigen::RowVector3d c = featurePosition(rest, corr, names[b]);
    for (int i = 0; i < rest.rows(); ++i)
      d.row(i) += wendland(rest.row(i), c, 24.0 * scale) * Eigen::RowVector3d(0, lift[b] * scale, 0.5 * scale);
  }
  return d;
}

double faceSmileBaseline(const AvatarMesh& mesh, const std::vector<Correspondence>& corr, FaceTarget target) {
  const Positions rest = mesh.positions();
  const Positions want = faceTarget(rest, corr, target, 1.0);
  std::vector<bool> isFeature(size_t(rest.rows()), false);
  for (const auto& c : corr) isFeature[size_t(c.vertex)] = true;
  double s2 = 0;
  long n = 0;
  for (int i = 0; i < rest.rows(); ++i)
    if (!isFeature[size_t(i)]) {
      s2 += want.row(i).squaredNorm();
      ++n;
    }
  return std::sqrt(s2 / double(n));
}

FaceScore runFaceSmile(const AvatarMesh& mesh, const std::vector<Correspondence>& corr, WidthRule rule, double scale,
                       double constantSigma, const KMeansOptions& km, int polynomialDegree, FaceTarget target) {
  FaceScore fs{rule};
  const Positions rest = mesh.positions() * scale;
  const Positions want = faceTarget(rest, corr, target, scale);

  std::vector<int> fv;
  for (const auto& c : corr) fv.push_back(c.vertex);
  Positions seeds(Eigen::Index(fv.size()), 3);
  for (size_t k = 0; k < fv.size(); ++k) seeds.row(Eigen::Index(k)) = rest.row(fv[k]);
  const auto labels = clusterVertices(rest, seeds, km).labels;
  WidthOptions wo;
  wo.constantSigma = constantSigma * scale;
  const auto widths = computeWidths(rule, rest, fv, labels, wo);
  for (const auto& w : widths) fs.meanSigma += w.sigma / double(widths.size());
  if (!isUnitless(rule)) fs.meanSigma /= scale;

  FeatureDisplacements d(Eigen::Index(fv.size()), 3);
  for (size_t k = 0; k < fv.size(); ++k) d.row(Eigen::Index(k)) = want.row(fv[k]);
  RbfOptions ro;
  ro.polynomialDegree = polynomialDegree;
  Positions got;
  try {
    got = RbfDeformer(rest, basisFrom(rest, fv, widths), ro).displacementAt(rest, d);
  } catch (const RbfConditionError&) {
    fs.illConditioned = true;
    fs.meanAll = fs.rmsAll = fs.maxAll = fs.rmsRegion = NAN;
    return fs;
  }
  std::vector<bool> isFeature(size_t(rest.rows()), false);
  for (int v : fv) isFeature[size_t(v)] = true;
  double sum = 0, sum2 = 0, reg2 = 0;
  long n = 0, nr = 0;
  for (int i = 0; i < rest.rows(); ++i) {
    if (isFeature[size_t(i)]) continue;
    const double e = (got.row(i) - want.row(i)).norm() / scale;
    sum += e;
    sum2 += e * e;
    fs.maxAll = std::max(fs.maxAll, e);
    ++n;
    if (want.row(i).norm() / scale > 0.5) {
      reg2 += e * e;
      ++nr;
    }
  }
  fs.meanAll = sum / double(n);
  fs.rmsAll = std::sqrt(sum2 / double(n));
  fs.rmsRegion = nr ? std::sqrt(reg2 / double(nr)) : 0.0;
  return fs;
}

}  // namespace fc::experiment
