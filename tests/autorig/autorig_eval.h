#pragma once
// Auto-placement against known landmark vertices (the population faces' landmarks.json): the
// error of each placed point is the distance from its vertex to the true vertex, in the face's
// inter-ocular distances (outer eye corners). On a remeshed copy the true vertex is the copy's
// vertex nearest to the original's true vertex.

#include "core/autorig/auto_place.h"
#include "core/features/feature_points.h"
#include "core/synth/feature_vertices.h"

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace fc::test {

struct PointError {
  int feature = -1;
  bool assigned = false, low = false;
  double confidence = 0;
  double errorIod = NAN;  // NaN when unassigned
};

struct PlacementScore {
  std::vector<PointError> points;
  int within005 = 0, total = 0, beyond015Unflagged = 0, unassigned = 0;
  double meanIod = 0, worstIod = 0;
};

// truePositions[f]: the true surface position of extended feature f (mesh frame), NaN if unknown.
inline PlacementScore scorePlacement(const AutoPlacement& a, const Positions& rest,
                                     const std::vector<Eigen::Vector3d>& truth) {
  PlacementScore s;
  const double iod = (truth[kRightEyeOuter] - truth[kLeftEyeOuter]).norm();
  double sum = 0;
  int n = 0;
  for (const PlacedPoint& p : a.points) {
    if (!std::isfinite(truth[size_t(p.feature)].x())) continue;
    PointError e;
    e.feature = p.feature;
    ++s.total;
    if (p.vertex >= 0) {
      e.assigned = true;
      e.low = p.lowConfidence;
      e.confidence = p.confidence;
      // The true vertex of a copy: its vertex nearest to the true position.
      Eigen::Index t = 0;
      (rest.rowwise() - truth[size_t(p.feature)].transpose()).rowwise().squaredNorm().minCoeff(&t);
      e.errorIod = (rest.row(p.vertex) - rest.row(t)).norm() / iod;
      sum += e.errorIod, ++n;
      s.worstIod = std::max(s.worstIod, e.errorIod);
      if (e.errorIod <= 0.05) ++s.within005;
      if (e.errorIod > 0.15 && !e.low) ++s.beyond015Unflagged;
    } else {
      ++s.unassigned;
    }
    s.points.push_back(e);
  }
  s.meanIod = n ? sum / n : NAN;
  return s;
}

// The true positions of the 16 points of a mesh with a landmarks.json beside it.
inline std::vector<Eigen::Vector3d> truePositions(const std::filesystem::path& landmarksJson, const Positions& rest) {
  std::vector<Eigen::Vector3d> t(extendedFeaturePoints().size(), Eigen::Vector3d::Constant(NAN));
  for (const FeatureVertex& fv : featureVertices(landmarksJson, int(rest.rows())))
    if (auto f = findFeaturePoint(fv.name)) t[size_t(*f)] = rest.row(fv.vertex).transpose();
  return t;
}

}  // namespace fc::test
