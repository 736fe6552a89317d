#pragma once
// The 12 (+4) feature-point correspondences of a new avatar placed without a click (issue 19):
//   1. facing: the avatar rendered from the six axis directions (core/synth's CPU renderer);
//      the one where the face detector is most confident is its front (mesh_orientation.h);
//   2. framing: in that view the detector's box and eye keypoints give the face centre on the
//      surface, the camera distance that makes the face a set share of the image, and the roll
//      that levels the eyes;
//   3. views: the face rendered from the front and nearby turns (yaw ±20°, pitch ±10°); in each
//      the detector and the 68-point landmark network (core/detect) place the 16 points, and
//      each pixel is cast onto the visible surface (surface_pick.h);
//   4. the views are combined per point (combine_views.h); a point on which some view was
//      outvoted is refined by reprojection (ReprojectionOptions); each is snapped to the nearest
//      vertex and given a confidence; points the views disagree on, or that no view found, stay
//      unassigned with the reason.
// Textured avatars are drawn textured, others shaded by the renderer's key light.

#include "core/autorig/combine_views.h"
#include "core/autorig/mesh_orientation.h"
#include "core/mesh/avatar_mesh.h"
#include "core/pose/head_pose.h"
#include "core/rig/rig.h"

#include <opencv2/core.hpp>

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fc {

// One point's move, in the face frame of a view (see AutoPlaceOptions::pointOffsets), as a
// function of the view's turn from the front: base + yaw/10° · perYaw10 + pitch/10° · perPitch10.
// The network's bias on a point changes as the face turns (a turned brow end or mouth corner
// is read nearer the face's outline), so one mean move for every view under-corrects some.
struct PointOffset {
  Eigen::Vector2d base = Eigen::Vector2d::Zero();
  Eigen::Vector2d perYaw10 = Eigen::Vector2d::Zero();
  Eigen::Vector2d perPitch10 = Eigen::Vector2d::Zero();
  Eigen::Vector2d at(const EulerDeg& turn) const {
    return base + (turn.yaw / 10.0) * perYaw10 + (turn.pitch / 10.0) * perPitch10;
  }
};

// Step 6 of docs/autorig.md: a combined point refined by reprojection. Casting one view's
// pixel onto the surface turns a small image error into a large surface error where the surface
// slopes away from that camera (the outer brow ends, the far mouth corner); the network's errors
// are image errors. So among the vertices near the combined point, the one whose projections
// best match the views' (offset) points — a robust sum of image distances in eye-distance units,
// each view weighted by the network's confidence — and that the frontmost view sees is taken.
struct ReprojectionOptions {
  bool enabled = true;
  double radiusIod = 0.4;           // candidates: surface points this near the combined point (IOD)
  double scaleEye = 0.05;           // Cauchy scale of an image distance (eye distances)
  int maxVisibilityChecks = 32;     // candidates tried, best first, for being visible
  int denseVertices = 2000;         // this many vertices near the point: no triangle samples needed
  // Refine only a point on which some view was outvoted (cast further than inlierIod from the
  // median): there the views' casts disagree along a sloping surface and the 3D median can
  // side with the wrong cluster. Refining every point measured worse (docs/autorig.md).
  bool onlyOutvoted = true;
};

struct AutoPlaceOptions {
  int imageSize = 512;              // square renders of the views, pixels
  int facingImageSize = 256;        // ... of the six axis renders (the detector runs at 128 px)
  double faceFraction = 0.35;       // face box height / image height in the views (chosen on training faces)
  std::vector<EulerDeg> views = {{0, 0, 0}, {-20, 0, 0}, {20, 0, 0}, {0, -10, 0}, {0, 10, 0}};
  // Search the six axis facings; off: the mesh's +Z with +Y up (or `orientation`).
  bool findFacing = true;
  std::optional<MeshOrientation> orientation;  // forced orientation (findFacing ignored)
  bool eyelids = true;              // also the 4 eyelid points (3.1–3.4)
  CombineOptions combine;
  ReprojectionOptions reprojection;
  double lowConfidence = 0.35;      // below this a placed point is flagged (chosen on training faces: docs/autorig.md)
  // Per point (extendedFeaturePoints() order), a move of the network's pixel in the face's own
  // 2D frame (origin between the outer eye corners, x along the eye line, y down; unit = the
  // eye distance in the image) before it is cast: the network marks dlib's iBUG points, a rig
  // wants the avatar's MPEG-4 vertices (landmarks.json), and the two differ on a few points
  // (brows' inner ends, lower lids). Empty = none. Default: calibrated on the population's
  // training faces (autoPlacePointOffsets(), docs/autorig.md).
  std::vector<PointOffset> pointOffsets;
  bool useDefaultOffsets = true;    // pointOffsets empty → autoPlacePointOffsets()
};

// The offsets calibrated on the training faces (fc_autorig_report --calibrate).
const std::vector<PointOffset>& autoPlacePointOffsets();

// One rendered view and what the network found in it (before any offset).
struct PlacementView {
  EulerDeg turn;                    // the view's turn from the front (AutoPlaceOptions::views)
  HeadPose pose;
  PinholeCamera camera;
  bool faceFound = false;
  std::vector<cv::Point2f> points;  // 16 (or 12), image pixels, extendedFeaturePoints() order
  std::vector<float> confidence;    // the network's, per point
};

struct PlacedPoint {
  int feature = -1;                 // index into extendedFeaturePoints()
  int vertex = -1;                  // -1: unassigned
  double confidence = 0;            // (0, 1], 0 when unassigned
  bool lowConfidence = false;       // assigned but below AutoPlaceOptions::lowConfidence
  int views = 0;                    // views that agreed on it
  double spreadIod = 0;             // their disagreement, in inter-ocular distances
  Eigen::Vector3d surface = Eigen::Vector3d::Zero();  // combined surface point before the snap
  double reprojectionEye = 0;       // refined points: RMS image distance to the views' points (eye distances); else 0
  std::string reason;               // why unassigned
};

struct AutoPlacement {
  MeshOrientation orientation;      // the front that was used
  double facingScore = 0;           // the detector's score in that axis view
  std::vector<std::pair<std::string, double>> facingScores;  // every axis view tried ("+Z", score)
  int viewsWithFace = 0;            // views in which the face (and its points) were found
  double iod = 0;                   // inter-ocular distance on the mesh (mesh units), 0 if unknown
  std::vector<PlacedPoint> points;  // one per feature point tried, extendedFeaturePoints() order
  std::string error;                // why nothing was placed (no face anywhere), else empty

  // The assigned points as rig correspondences (feature order).
  std::vector<Correspondence> correspondences() const;
  int assignedCount() const;
};

class AutoPlaceCancelled : public std::runtime_error {
 public:
  AutoPlaceCancelled() : std::runtime_error("auto-placement cancelled") {}
};

struct PlacementViews {
  MeshOrientation orientation;
  double facingScore = 0;
  std::vector<std::pair<std::string, double>> facingScores;
  std::vector<PlacementView> views;
  std::string error;                // no face anywhere: why
};

// fraction in [0, 1] and the stage's name; return false to cancel (autoPlaceCorrespondences
// then throws AutoPlaceCancelled). Called from the thread that runs the placement.
using AutoPlaceProgress = std::function<bool(double fraction, const std::string& stage)>;

// Throws DetectError if the detector or landmark network models are missing, std::runtime_error
// if the avatar's texture cannot be read, std::invalid_argument for an empty mesh.
AutoPlacement autoPlaceCorrespondences(const AvatarMesh& mesh, const AutoPlaceOptions& options = {},
                                       const AutoPlaceProgress& progress = {});

// The two halves of autoPlaceCorrespondences: stages 1–3 (facing, framing, the views and the
// network's points in each) and stage 4 (offsets, casting, combining, refining, snapping). Split so the
// offsets can be calibrated on the views of faces whose true vertices are known.
PlacementViews renderPlacementViews(const AvatarMesh& mesh, const AutoPlaceOptions& options = {},
                                    const AutoPlaceProgress& progress = {});
AutoPlacement placeFromViews(const AvatarMesh& mesh, const PlacementViews& views, const AutoPlaceOptions& options = {});

// The network's point moved by an offset in the face frame of its view (see pointOffsets).
cv::Point2f offsetPoint(const PlacementView& view, int feature, const Eigen::Vector2d& offset);
// The inverse: the offset that would move the view's point onto `target` (calibration).
Eigen::Vector2d offsetTo(const PlacementView& view, int feature, const cv::Point2f& target);

}  // namespace fc
