#include "core/rig/compute_widths.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <set>
#include <stdexcept>

namespace fc {
namespace {

double averageDistance(const Positions& f) {
  double sum = 0;
  int pairs = 0;
  for (int i = 0; i < f.rows(); ++i)
    for (int j = i + 1; j < f.rows(); ++j) {
      sum += (f.row(i) - f.row(j)).norm();
      ++pairs;
    }
  return pairs ? sum / pairs : 0.0;
}

double distribution(const Positions& f) {
  if (f.rows() == 0) return 0.0;
  const Eigen::RowVector3d mean = f.colwise().mean();
  return std::sqrt((f.rowwise() - mean).rowwise().squaredNorm().mean());
}

// S⁻¹ of the points, eigenvalues floored (see header). Returns false when all points coincide.
bool flooredInverseCovariance(const Positions& pts, double floorRatio, Eigen::Matrix3d* inv) {
  const Eigen::RowVector3d mean = pts.colwise().mean();
  const Eigen::MatrixXd c = pts.rowwise() - mean;
  const Eigen::Matrix3d s = (c.transpose() * c) / double(pts.rows());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(s);
  Eigen::Vector3d ev = es.eigenvalues();
  const double top = ev.maxCoeff();
  if (!(top > 0)) return false;
  for (int i = 0; i < 3; ++i) ev[i] = std::max(ev[i], floorRatio * top);
  *inv = es.eigenvectors() * ev.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
  return true;
}

}  // namespace

std::vector<ClusterWidth> computeWidths(WidthRule rule, const Positions& vertices,
                                        const std::vector<int>& featureVertices, const std::vector<int>& labels,
                                        const WidthOptions& opt) {
  const int k = int(featureVertices.size());
  Positions features(k, 3);
  for (int i = 0; i < k; ++i) {
    if (featureVertices[i] < 0 || featureVertices[i] >= vertices.rows())
      throw std::out_of_range("computeWidths: feature vertex out of range");
    features.row(i) = vertices.row(featureVertices[i]);
  }
  std::vector<ClusterWidth> out(static_cast<size_t>(k));
  auto fillAll = [&](double sigma, WidthRule r) {
    for (auto& w : out) {
      w.sigma = sigma;
      w.rule = r;
      w.metric.setIdentity();
    }
  };
  switch (rule) {
    case WidthRule::Constant: fillAll(opt.constantSigma, rule); return out;
    case WidthRule::AverageDistance: fillAll(averageDistance(features), rule); return out;
    case WidthRule::Distribution: fillAll(distribution(features), rule); return out;
    case WidthRule::Manual: throw std::invalid_argument("computeWidths: 'manual' is an override, not a rule");
    default: break;
  }

  if (labels.size() != size_t(vertices.rows()))
    throw std::invalid_argument("computeWidths: one label per vertex expected");
  const std::set<int> major(featureVertices.begin(), featureVertices.end());
  std::vector<std::vector<int>> members(static_cast<size_t>(k));
  for (int i = 0; i < int(labels.size()); ++i)
    if (labels[size_t(i)] >= 0 && labels[size_t(i)] < k) members[size_t(labels[size_t(i)])].push_back(i);

  const double fallback = averageDistance(features);
  for (int c = 0; c < k; ++c) {
    ClusterWidth& w = out[size_t(c)];
    const auto& m = members[size_t(c)];
    Positions pts(Eigen::Index(m.size()), 3);
    for (size_t i = 0; i < m.size(); ++i) pts.row(Eigen::Index(i)) = vertices.row(m[i]);
    Eigen::Matrix3d sInv;
    bool ok = m.size() >= 2 && flooredInverseCovariance(pts, opt.eigenFloor, &sInv);
    double best = -1, bestLength = 0;
    if (ok) {
      const Eigen::Vector3d xk = features.row(c).transpose();
      for (int i : m) {
        if (major.count(i)) continue;  // eq. 12 measures to the furthest *non-major* point
        const Eigen::Vector3d d = vertices.row(i).transpose() - xk;
        const double dm = std::sqrt(std::max(0.0, d.dot(sInv * d)));
        if (dm > best) {
          best = dm;
          bestLength = d.norm();
        }
      }
      ok = best > 0;
    }
    if (!ok) {
      w = ClusterWidth{fallback, WidthRule::AverageDistance, Eigen::Matrix3d::Identity()};
      continue;
    }
    w.rule = rule;
    w.metric.setIdentity();
    if (rule == WidthRule::Mahalanobis) {
      w.sigma = best;  // unit-less, used as a length: the literal reading
    } else if (rule == WidthRule::MahalanobisLength) {
      w.sigma = bestLength;
    } else {
      w.sigma = best;
      w.metric = sInv;
    }
  }
  return out;
}

}  // namespace fc
