#include "core/rig/update_rig.h"

#include "core/rig/compute_widths.h"
#include "core/rig/mesh_hash.h"
#include "core/rig/rig_error.h"

namespace fc {

std::vector<int> featureVertices(const Rig& rig) {
  std::vector<int> v;
  v.reserve(rig.correspondences.size());
  for (const auto& c : rig.correspondences) v.push_back(c.vertex);
  return v;
}

bool reclusterRig(Rig& rig, const Positions& rest, const ProgressFn& progress, const std::atomic<bool>* cancel) {
  const auto fv = featureVertices(rig);
  if (fv.empty()) throw RigError("correspondences", "a rig needs at least one correspondence");
  Positions seeds(Eigen::Index(fv.size()), 3);
  for (size_t i = 0; i < fv.size(); ++i) {
    if (fv[i] < 0 || fv[i] >= rest.rows())
      throw RigError("correspondences[" + std::to_string(i) + "].vertex", "not a vertex of the mesh");
    seeds.row(Eigen::Index(i)) = rest.row(fv[i]);
  }
  ClusterResult r = clusterVertices(rest, seeds, rig.clustering, progress, cancel);
  if (r.cancelled) return false;
  Rig next = rig;
  next.setLabels(std::move(r.labels));
  recomputeWidths(next, rest);
  rig = std::move(next);
  return true;
}

void recomputeWidths(Rig& rig, const Positions& rest) {
  if (rig.labels().size() != size_t(rest.rows()))
    throw RigError("clusters.labels", "one label per mesh vertex expected (run the clustering first)");
  rig.widths = computeWidths(rig.widthRule, rest, featureVertices(rig), rig.labels(), rig.widthOptions);
}

Rig makeRig(const AvatarMesh& mesh, const std::string& meshPath, std::vector<Correspondence> correspondences,
            WidthRule rule, const KMeansOptions& clustering, const ProgressFn& progress,
            const std::atomic<bool>* cancel) {
  Rig rig;
  rig.mesh = {meshPath, meshHash(mesh), mesh.vertexCount()};
  rig.correspondences = std::move(correspondences);
  rig.clustering = clustering;
  rig.widthRule = rule;
  if (!reclusterRig(rig, mesh.positions(), progress, cancel)) throw RigError("", "cancelled");
  return rig;
}

}  // namespace fc
