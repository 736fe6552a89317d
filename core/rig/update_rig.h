#pragma once
// The edits the studio and the CLI make to a rig, each keeping the rig consistent: new
// clusters invalidate widths, so reclustering recomputes them by the rig's rule.

#include "core/mesh/avatar_mesh.h"
#include "core/rig/cluster_vertices.h"
#include "core/rig/rig.h"

#include <atomic>

namespace fc {

// correspondence k's vertex, for every k.
std::vector<int> featureVertices(const Rig& rig);

// Re-run K-means (rig.clustering) seeded at the correspondences, then recompute widths.
// Returns false and leaves the rig untouched when cancelled.   rest: N×3
bool reclusterRig(Rig& rig, const Positions& rest, const ProgressFn& progress = {},
                  const std::atomic<bool>* cancel = nullptr);

// Widths by rig.widthRule from the current clusters (overrides are kept).   rest: N×3
void recomputeWidths(Rig& rig, const Positions& rest);

// A complete rig for a mesh: correspondences → clusters → widths, with mesh reference.
// meshPath is stored as given (callers make it relative to where the rig file will live).
Rig makeRig(const AvatarMesh& mesh, const std::string& meshPath, std::vector<Correspondence> correspondences,
            WidthRule rule = WidthRule::MahalanobisLength, const KMeansOptions& clustering = {},
            const ProgressFn& progress = {}, const std::atomic<bool>* cancel = nullptr);

}  // namespace fc
