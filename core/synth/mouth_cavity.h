#pragma once
// A dark mouth cavity for the synthetic harness (issue 17). A FaceMesh face has a hole
// between the inner lips, so a renderer shows the background through a parted mouth, which
// no camera would: a real open mouth is a dark cavity, and a tracker that follows the lips
// must not be helped (or fooled) by the scene behind the head. The cavity is plain mesh data
// appended after the face's 468 vertices — a tube from the inner-lip loop set back about
// 10 mm (0.11 IOD) into the head, closed by a back wall — so every SyntheticRenderer draws
// it without knowing of it. Its texture coordinates point at the darkest spot of the
// face's own texture (untextured faces get their flat colour: no cavity colour then).
// The rig never sees it: only the harness's render mesh carries it, and its vertices are
// recomputed from the (deformed) face each frame, so it follows the lips.

#include "core/mesh/avatar_mesh.h"
#include "core/synth/face_mesh_groups.h"

#include <vector>

namespace fc {

class MouthCavity {
 public:
  // The inner-lip loop comes from lipsLowerInner (78 … 308) and lipsUpperInner; depth in IOD.
  explicit MouthCavity(const FaceMeshLandmarks& landmarks = builtinFaceMeshLandmarks(), double depthIod = 0.11);

  int vertexCount() const { return 2 * int(loop_.size()) + 1; }  // appended after the face's
  const std::vector<int>& lipLoop() const { return loop_; }

  // The face (kFaceMeshVertexCount vertices) with the cavity's vertices and triangles
  // appended, for a renderer. Throws std::invalid_argument for another vertex count.
  AvatarMesh addTo(const AvatarMesh& face) const;
  // Face rows (the first kFaceMeshVertexCount are used) + the cavity's vertices placed from
  // them: the positions to render a mesh made by addTo with.
  Positions appendTo(const Positions& face) const;
  // True if a render mesh of this vertex count carries a cavity.
  bool carriedBy(int vertexCount) const { return vertexCount == kFaceMeshVertexCount + this->vertexCount(); }

 private:
  std::vector<int> loop_;  // counter-clockwise seen from the front (+Z)
  double depthIod_;
};

}  // namespace fc
