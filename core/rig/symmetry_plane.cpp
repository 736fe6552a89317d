#include "core/rig/symmetry_plane.h"

#include "core/features/feature_points.h"

#include <Eigen/Eigenvalues>

#include <map>
#include <string>

namespace fc {

SymmetryPlane meanXSymmetryPlane(const Positions& rest) {
  SymmetryPlane p;
  p.normal = {1, 0, 0};
  p.offset = rest.rows() ? rest.col(0).mean() : 0.0;
  return p;
}

SymmetryPlane fitSymmetryPlane(const Positions& rest, const std::vector<Correspondence>& corr) {
  const auto& defs = extendedFeaturePoints();
  std::map<int, int> vertexOf;  // feature → vertex
  for (const auto& c : corr)
    if (c.feature >= 0 && c.feature < int(defs.size()) && c.vertex >= 0 && c.vertex < rest.rows())
      vertexOf[c.feature] = c.vertex;

  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  Eigen::RowVector3d sumDiff = Eigen::RowVector3d::Zero();
  std::vector<Eigen::RowVector3d> onPlane;  // midpoints of pairs, and midline points
  for (const auto& [f, v] : vertexOf) {
    const int m = defs[size_t(f)].mirror;
    if (m == f) {
      onPlane.push_back(rest.row(v));
      continue;
    }
    auto it = vertexOf.find(m);
    if (it == vertexOf.end() || m < f) continue;  // each pair once
    // Orient the difference right → left so that the normal points to the subject's left.
    const bool fIsLeft = std::string(defs[size_t(f)].name).find("_left") != std::string::npos;
    const Eigen::RowVector3d left = fIsLeft ? rest.row(v) : rest.row(it->second);
    const Eigen::RowVector3d right = fIsLeft ? rest.row(it->second) : rest.row(v);
    const Eigen::RowVector3d d = left - right;
    scatter += d.transpose() * d;
    sumDiff += d;
    onPlane.push_back(0.5 * (left + right));
  }
  if (scatter.isZero(0)) return meanXSymmetryPlane(rest);

  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(scatter);
  SymmetryPlane p;
  p.normal = es.eigenvectors().col(2).transpose().normalized();  // largest eigenvalue
  if (p.normal.dot(sumDiff) < 0) p.normal = -p.normal;
  double sum = 0;
  for (const auto& x : onPlane) sum += p.normal.dot(x);
  p.offset = sum / double(onPlane.size());
  return p;
}

}  // namespace fc
