#pragma once
// The rig settings new rigs start with (CLI `rig init` and the studio), from the measurements
// in docs/width-rules.md: the constant width rule with σ = 0.09 × the outer-eye-corner distance,
// and a K-means region of influence of 0.2 × that distance. Tied to the face's own size, so
// they hold in any mesh unit.
#include "core/mesh/avatar_mesh.h"
#include "core/rig/rig.h"

#include <optional>

namespace fc {

constexpr double kRecommendedSigmaPerEyeDistance = 0.09;
constexpr double kRecommendedInfluencePerEyeDistance = 0.2;

// Distance between the vertices of the outer eye corners (3.12, 3.7), if both are assigned.   rest: N×3
std::optional<double> eyeCornerDistance(const Rig& rig, const Positions& rest);

// Sets widthRule, widthOptions.constantSigma and clustering.influenceRadius. Without both eye
// corners (a mesh with no landmarks yet), the bounding-box diagonal stands in for the face size
// (eye distance ≈ 0.45 × the diagonal on the default avatar). Does not recluster.   rest: N×3
void applyRecommendedSettings(Rig& rig, const Positions& rest);

}  // namespace fc
