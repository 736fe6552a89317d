#include "core/rig/check_rig.h"

#include "core/features/feature_points.h"
#include "core/rig/mesh_hash.h"
#include "core/rig/rig_error.h"

#include <cmath>
#include <set>

namespace fc {
namespace {
std::string at(const char* array, size_t i, const char* member) {
  return std::string(array) + "[" + std::to_string(i) + "]" + (member[0] ? std::string(".") + member : "");
}
}  // namespace

void checkRig(const Rig& rig, int n) {
  const int k = rig.featureCount();
  if (k == 0) throw RigError("correspondences", "empty: a rig needs at least one feature point");
  std::set<int> features, vertices;
  for (size_t i = 0; i < rig.correspondences.size(); ++i) {
    const auto& c = rig.correspondences[i];
    if (c.feature < 0 || c.feature >= int(extendedFeaturePoints().size()))
      throw RigError(at("correspondences", i, "feature"), "unknown feature point");
    if (!features.insert(c.feature).second)
      throw RigError(at("correspondences", i, "feature"), std::string("'") + extendedFeaturePoints()[size_t(c.feature)].name + "' appears twice");
    if (c.vertex < 0 || c.vertex >= n)
      throw RigError(at("correspondences", i, "vertex"), "vertex " + std::to_string(c.vertex) + " is not in the mesh (0.." + std::to_string(n - 1) + ")");
    if (!vertices.insert(c.vertex).second)
      throw RigError(at("correspondences", i, "vertex"), "vertex " + std::to_string(c.vertex) + " is used by two feature points");
  }
  const auto& labels = rig.labels();
  if (labels.size() != size_t(n))
    throw RigError("clusters.labels", std::to_string(labels.size()) + " labels for " + std::to_string(n) + " vertices");
  for (size_t i = 0; i < labels.size(); ++i)
    if (labels[i] < -1 || labels[i] >= k)
      throw RigError(at("clusters.labels", i, ""), "label " + std::to_string(labels[i]) + " is not -1 or a cluster 0.." + std::to_string(k - 1));
  if (rig.widths.size() != size_t(k))
    throw RigError("widths.clusters", std::to_string(rig.widths.size()) + " widths for " + std::to_string(k) + " clusters");
  for (size_t i = 0; i < rig.widths.size(); ++i)
    if (!(rig.widths[i].sigma > 0) || !std::isfinite(rig.widths[i].sigma))
      throw RigError(at("widths.clusters", i, "sigma"), "must be a positive number");
  for (const auto& [c, s] : rig.overrides) {
    if (c < 0 || c >= k) throw RigError("widths.overrides", "cluster " + std::to_string(c) + " does not exist");
    if (!(s > 0) || !std::isfinite(s)) throw RigError("widths.overrides", "sigma of cluster " + std::to_string(c) + " must be positive");
  }
  if (rig.rbf.polynomialDegree < -1 || rig.rbf.polynomialDegree > 1)
    throw RigError("rbf.polynomial_degree", "must be -1 (none), 0 or 1");
  if (!(rig.rbf.conditionLimit > 1)) throw RigError("rbf.condition_limit", "must be greater than 1");
}

void checkRigMatchesMesh(const Rig& rig, const AvatarMesh& mesh) {
  if (rig.mesh.vertexCount != mesh.vertexCount())
    throw RigError("mesh.vertices", "rig is for a mesh of " + std::to_string(rig.mesh.vertexCount) +
                                        " vertices, this mesh has " + std::to_string(mesh.vertexCount()));
  const std::string h = meshHash(mesh);
  if (rig.mesh.hash != h)
    throw RigError("mesh.hash", "rig was made for another mesh (rig " + rig.mesh.hash + ", mesh " + h + ")");
  checkRig(rig, mesh.vertexCount());
}

}  // namespace fc
