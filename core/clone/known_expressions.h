#pragma once
// Known expressions for ground truth (issue 6, "measured, not assumed"): smile, mouth open,
// brow raise and blink, each a displacement of the rig's feature vertices by an amount given
// in inter-ocular distances (IOD) of the avatar, so the truth is the same fraction on any
// rig. The rig's RBF turns them into a whole deformed face for the renderer; the cloning
// pipeline must then recover the same displacements from the rendered images.

#include "core/mesh/avatar_mesh.h"
#include "core/rig/rbf_deformer.h"
#include "core/rig/rig.h"

#include <string>
#include <vector>

namespace fc {

// Rows: one per extendedFeaturePoints() entry. Columns x, y, z. The frame (mesh or head) and
// unit depend on the function that returns it.
using FeatureTable = Eigen::Matrix<double, Eigen::Dynamic, 3>;
FeatureTable zeroFeatureTable();

const std::vector<std::string>& knownExpressionNames();  // smile, mouth_open, brow_raise, blink

// Mesh-frame displacement (mesh units) of every feature point for `name` at `strength`
// (1 = the full expression). Throws std::invalid_argument for an unknown name. Blink needs
// the eyelid points in the rig; without them it moves nothing.
FeatureTable knownExpression(const std::string& name, const Rig& rig, const Positions& rest, double strength = 1);

// The rig's K×3 centre displacements for a per-feature table (features the rig lacks: ignored).
FeatureDisplacements rigDisplacements(const Rig& rig, const FeatureTable& perFeature);

// Inter-ocular distance of the rest mesh (outer eye corners' vertices), mesh units.
double rigInterOcular(const Rig& rig, const Positions& rest);

// A timeline of expressions: each segment eases in over its first third, holds, eases out
// over its last third. Overlapping segments add.
struct ExpressionSegment {
  std::string name;
  int startFrame = 0;
  int frames = 30;
  double strength = 1;
};

// A segment's envelope at a frame (0 outside it, 1 while it holds; strength not applied).
double segmentEnvelope(const ExpressionSegment& segment, int frame);

class ExpressionTimeline {
 public:
  ExpressionTimeline(const Rig& rig, const Positions& rest, std::vector<ExpressionSegment> segments);
  FeatureTable at(int frame) const;  // mesh-frame feature displacements
  const std::vector<ExpressionSegment>& segments() const { return segments_; }

 private:
  std::vector<ExpressionSegment> segments_;
  std::vector<FeatureTable> full_;  // each segment's expression at strength 1
};

}  // namespace fc
