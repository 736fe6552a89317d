#pragma once
// The face's relief on the cylinder (issue 16, "a face-shaped surface fitted onto the
// cylinder"): the paper's cylinder is the head model, and a face is not a cylinder — the
// nose stands out, the eye sockets and the cheeks' sides fall back. That shape error turns
// into rotation error (on the training faces, a pure yaw of ±45° read 3–4° of pitch). The
// relief is a radial offset h(θ, η) from the cylinder in units of its radius, with θ the
// cylinder's angle (0 = the face's midline) and η = y / halfHeight, so the surface is
//   ρ(θ, y) = radius · (1 + h(θ, y / halfHeight)).
// It is the mean face of the population's TRAINING faces expressed in the frame of the cylinder
// that initialCylinder fits to a face's feature points (the same span proportions), so it
// scales with whatever cylinder the tracker starts from: the tracker keeps the paper's
// cylinder parametrisation (θ, y), its oval, its Jacobian (eq. 5 needs only the 3D points).
// The mean face is written to resources/track/face_relief.yml by
// `facecloner evaluate-pose --split train --write-face-relief FILE`.

#include "core/mesh/avatar_mesh.h"

#include <array>
#include <filesystem>
#include <memory>
#include <vector>

namespace fc {

// The mean face the relief is rasterised from, in the cylinder's normalised frame: x and z in
// units of the radius, y in units of the half height, the axis through the origin, the
// cylinder's front (θ = 0, y = 0) at (0, 0, −1) on the face's surface at the span centre.
struct MeanFace {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  int faces = 0;  // how many faces were averaged
};

struct FaceRelief {
  int cols = 0, rows = 0;   // θ samples × η samples
  double thetaMax = 0;      // rad; the grid spans θ ∈ [−thetaMax, thetaMax]
  double etaMax = 0;        // the grid spans η ∈ [−etaMax, etaMax]
  std::vector<float> h;     // rows × cols, row-major (η down, θ right); radial offset / radius
  float minOffset = 0, maxOffset = 0;  // range of h (bounds for ray casting)
  std::shared_ptr<const MeanFace> face;  // what it was rasterised from (for orientedRelief)

  bool empty() const { return h.empty(); }
  // Bilinear; θ and η clamped to the grid (the surface continues as its edge beyond it).
  double at(double theta, double eta) const;
  // ∂h/∂θ (per rad) and ∂h/∂η, by central differences of the bilinear surface.
  void gradient(double theta, double eta, double& dTheta, double& dEta) const;
};

// The mean of `faces` (MediaPipe FaceMesh topology, 468 vertices, mesh frame +Y up, face
// toward +Z; each scaled so its outer eye corners are 90 mm apart before the mean; the
// triangles are the first face's: the topology is shared), placed as initialCylinder places
// the cylinder from the feature points (span from the eye-corner midpoints and mouth corners,
// kCylinder…PerEyeCorner… proportions) with its front on the face's surface at the span
// centre. Throws std::invalid_argument when a face is not a 468-vertex mesh or there is none.
MeanFace buildMeanFace(const std::vector<AvatarMesh>& faces);

// The relief of `face` turned by `rotation` (head frame, about the cylinder's front point) on a
// cylinder of `halfHeightPerRadius` proportions: the face as it sits when the first frame's
// face is not frontal (its rotation measured by the landmark pose, landmark_pose.h). The
// tracker's frame stays the first frame's (R = I there); the surface is turned instead.
FaceRelief orientedRelief(std::shared_ptr<const MeanFace> face, const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity(),
                          double halfHeightPerRadius = 1);

void writeMeanFace(const std::filesystem::path& file, const MeanFace& face);
// Throws std::runtime_error when the file is missing or malformed.
MeanFace readMeanFace(const std::filesystem::path& file);
// The frontal relief of resources/track/face_relief.yml (the training faces' mean face), read
// once; nullptr when it is not there.
std::shared_ptr<const FaceRelief> defaultFaceRelief();

}  // namespace fc
