#include "core/rig/mirror_correspondence.h"

#include "core/features/feature_points.h"

#include <limits>
#include <stdexcept>

namespace fc {

int mirrorVertex(const Positions& rest, const SymmetryPlane& plane, int vertex) {
  if (vertex < 0 || vertex >= rest.rows()) throw std::out_of_range("mirrorVertex: vertex out of range");
  const Eigen::RowVector3d target = plane.reflect(rest.row(vertex));
  // A linear scan: this runs once per click in the studio, and 100k squared distances
  // take well under a millisecond, so a spatial index would not pay for itself.
  Eigen::Index best = 0;
  (rest.rowwise() - target).rowwise().squaredNorm().minCoeff(&best);
  return int(best);
}

Correspondence mirrorCorrespondence(const Correspondence& c, const Positions& rest, const SymmetryPlane& plane) {
  const auto& defs = extendedFeaturePoints();
  if (c.feature < 0 || c.feature >= int(defs.size())) throw std::out_of_range("mirrorCorrespondence: unknown feature");
  return {defs[size_t(c.feature)].mirror, mirrorVertex(rest, plane, c.vertex)};
}

}  // namespace fc
