#pragma once
// Expressions as ground truth that does not come from the rig under test (issue 17): a
// displacement field over a face in MediaPipe FaceMesh topology (468 vertices), built from
// the face's own landmark groups and smooth geometric falloffs. It uses nothing of core/rig
// (no RBF, no correspondences), so a clone evaluation that renders it measures the pipeline
// against an independent deformation, not the rig against itself.
//
// Written by hand because no library makes facial expressions on this topology: MediaPipe
// reads a face and does not deform one, its blendshape model (ARKit names) outputs weights
// only, and the morphable models that do deform (FLAME, BFM) use other topologies, need
// licensed data and are not packaged for Debian.
//
// Frame and units. Input and output are in the mesh frame (+Y up, face toward +Z, mesh
// units). Amplitudes are fractions of the face's inter-ocular distance IOD = |v33 − v263|
// (outer eye corners), laid out in a face frame: x from v33 to v263 (so a tilted face keeps
// its expressions face-relative), z the mesh's +Z made orthogonal to x (forward), y = z × x
// (up). "Up", "out", "forward" below are in that frame; "out" is away from the midline.
//
// The expressions at strength 1 (strength scales them; jaw_open solves its angle so the drop
// is linear in strength; combine by adding displacements):
//  * jaw_open — the lower jaw rotates about an axis parallel to x, 0.9 IOD behind the outer
//    eye corners and 0.05 IOD above the lip line: behind and below the ears, where the
//    opening's instantaneous centre lies (the condyle turns and slides forward at once).
//    The angle is solved so the lower lip centre (17) drops exactly 0.30 IOD; it moves back
//    ≈ 0.08–0.10, the chin (152) ≈ 0.23 down and 0.16–0.20 back. Lower lip (lipsLower*) and
//    chin follow fully, the upper lip (lipsUpper*) not, the mouth corners by 0.45 (they drop
//    ≈ 0.12); other skin by a smooth band about a line that runs along the lip line between
//    the corners and rises over the cheeks (the cheeks stretch; nothing at the eyes). The
//    upper lip lifts 0.025 IOD at its centre, fading toward the corners and over 0.06 IOD
//    above the lip; the corners move 0.02 IOD toward the midline. The lips part by ≈ 0.32.
//  * smile — each mouth corner moves 0.06 IOD out and 0.05 up, sliding along the face's
//    surface (depth follows the cheek). The lips follow by (distance from the midline /
//    half mouth width)², the skin by a Gaussian about the corner (σ 0.10 IOD) and a band along
//    the corner → nose-wing line (the nasolabial region, σ 0.05, fading toward the nose).
//    Cheeks (about 205/425) rise 0.03 IOD and bulge 0.015 forward (σ 0.12); the upper lip
//    centre rises 0.01. Nothing moves at or above the lower eyelids.
//  * brow_raise — the brows (*EyebrowUpper/Lower) rise 0.075 IOD, sliding along the
//    forehead; the forehead above follows, fading to 40 % at its top; the skin between brow
//    and upper-lid margin by a smoothstep from 0 at the margin; nothing at or below the lid
//    margins (the eyes and eye corners do not move); fading out 0.12 IOD past the brow ends.
//  * brow_down — the same region 0.04 IOD down, and the inner brow ends 0.02 IOD toward the
//    midline (corrugator), fading with σ 0.07 IOD about them.
//  * pucker — the lips move 0.06 IOD forward and toward the midline in proportion to their
//    distance from it, the corners 0.07 IOD each (mouth 0.14 IOD narrower); the skin around
//    follows with a Gaussian of its distance to the outer lip contour (σ 0.06 IOD).
//  * blink — each upper-lid margin (*EyeUpper0) moves down, in y and z, to a line 15 % of the
//    lid gap above the lower-lid margin (*EyeLower0), which rises to meet it: the eye closes.
//    The upper-lid skin follows by (1 − t)² up to the lower brow line, the lower-lid skin by
//    (1 − t)² over 0.12 IOD; the eye corners do not move.

#include "core/mesh/avatar_mesh.h"
#include "core/synth/face_mesh_groups.h"
#include "core/synth/feature_vertices.h"

#include <string>
#include <vector>

namespace fc {

struct ExpressionAmount {
  std::string name;
  double strength = 1;
};

class ExpressionField {
 public:
  // rest: the face's mesh-frame vertices, kFaceMeshVertexCount rows (extra rows, such as a
  // mouth cavity appended after them, are ignored). Throws std::invalid_argument if there
  // are fewer rows or the eye corners coincide.
  explicit ExpressionField(const Positions& rest, const FaceMeshLandmarks& landmarks = builtinFaceMeshLandmarks());

  // jaw_open, smile, brow_raise, brow_down, pucker, blink.
  static const std::vector<std::string>& names();

  double interOcular() const { return iod_; }  // mesh units
  const Positions& rest() const { return rest_; }

  // Mesh-frame displacement (mesh units) of every face vertex, kFaceMeshVertexCount rows.
  // Throws std::invalid_argument for an unknown name.
  Positions displacement(const std::string& name, double strength = 1) const;
  Positions displacement(const std::vector<ExpressionAmount>& amounts) const;  // the sum
  Positions deformed(const std::vector<ExpressionAmount>& amounts) const;      // rest + the sum

 private:
  Positions jawOpen(double s) const;
  Positions smile(double s) const;
  Positions brows(double up, double inward) const;
  Positions pucker(double s) const;
  Positions blink(double s) const;
  // Local-frame (IOD) displacements → mesh frame (mesh units).
  Positions toMesh(const Eigen::Matrix<double, Eigen::Dynamic, 3>& local) const;
  // Local depth of the rest surface under (x, y): a Gaussian-weighted mean of the vertices'
  // depths, so skin can slide along the face.
  double surfaceDepth(double x, double y) const;

  Positions rest_;
  double iod_ = 0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes_ = Eigen::Matrix3d::Identity();  // columns: face x, y, z in the mesh frame
  Eigen::Matrix<double, Eigen::Dynamic, 3> local_;      // rest vertices in the face frame, IOD
  std::vector<char> upperLip_, lowerLip_, brow_;   // membership of the lip and brow groups
  std::vector<double> jawWeight_, lipLift_, eyeMask_;  // per vertex, precomputed (see the .cpp)
  // Mouth centre x, half width (corner to centre), lip-line height, jaw axis (y, z): face frame, IOD.
  double mouthX_ = 0, mouthHalfWidth_ = 0, lipLineY_ = 0, jawPivotY_ = 0, jawPivotZ_ = 0;
  FaceMeshLandmarks lm_;
};

// The true displacement of each feature point, in the head frame (x right, y down, z away
// from the camera: SyntheticHead's frame) and in IOD, for these expressions: one row per
// extendedFeaturePoints() entry (columns x, y, z), zero for points `features` does not name.
// The features come from the avatar's landmarks.json (featureVertices); indices must be face
// vertices (< kFaceMeshVertexCount).
Eigen::Matrix<double, Eigen::Dynamic, 3> expressionFeatureTruth(const ExpressionField& field,
                                                                const std::vector<FeatureVertex>& features,
                                                                const std::vector<ExpressionAmount>& amounts);

}  // namespace fc
