#pragma once
// The pose-stabilised face frame (paper §4: "head motion is not mistaken for expression").
// Its pixels are the neutral frame's face-box pixels, each tied at calibration to the 3D
// head-frame point it shows (on the fitted face prior, else on the tracker's cylinder).
// Warping a later frame through its head pose brings every such point back to where it was
// at neutral, so in this frame a rigid head motion changes nothing and whatever still moves
// is expression. Tracking the features here is the paper's eq. 13–16 done before, not after,
// the optical flow: δv = (T·R)⁻¹·v_p − v_f becomes a difference of two head points.

#include "core/clone/face_shape_prior.h"
#include "core/clone/model_motion_transfer.h"
#include "core/pose/head_pose.h"
#include "core/track/cylinder_model.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace fc {

struct StabilisedFaceOptions {
  // When > 0, the scale: the neutral outer eye corners are iodPx stabilised pixels apart (the
  // frame spans the face box plus margins at that scale, within ½–2× the width rule's). Every
  // pixel size of the feature stage (LK's window, the high pass, the eyelid profile) is in these
  // pixels. With the width rule (0, the default) the eye distance follows the detector's box:
  // 106 px on the built-in astronaut the feature stage was developed on, 71–88 px on the
  // population's faces, where a 9 px window covers up to 1.5× more of the face and an outer
  // brow's window reaches the black border beside the face prior. Off: chosen on the 16
  // training faces (78 / 90 / 95 / 100 / 105 / 120 px), 105 lowered the error on moving points
  // (still 1.58 → 1.40 % IOD, moving 2.38 → 2.17 %) and the false δv (0.231 → 0.198 %, 0.908 →
  // 0.810 %); on the test faces the error fell too (1.88 → 1.54 %, 2.51 → 2.38 %) and every
  // still-head gain rose, but the upper lids were read worse (0.42 → 0.73 % IOD), the false δv
  // rose (0.196 → 0.230 %, 0.987 → 1.015 %) and a brow raise fired eyeBlinkLeft at 0.96 on test
  // face voc001009_woman (its left upper lid read shut); the drawn face's pure turn read
  // 1.91 → 2.10 %. With the eyelids' dark band (eyelid_profile.h) the lids and the false δv are
  // better at 105 on both splits, but on the test face a brow lowering then fires
  // browOuterUpLeft at 0.25 / 0.31 (generic / own patterns; ArkitTracked's bounds 0.2 / 0.1),
  // its left outer brow now read (gain 0.50 → 0.90), and the drawn face's turn stays 2.09 %
  // (docs/cloning.md, session 14).
  double iodPx = 0;
  int width = 192;  // the width the face box plus margins is scaled to (iodPx = 0, or no eye corners)
  double margin = 0.15;  // box grown by this fraction on every side, so LK windows near the edge see texture
  bool useShapePrior = true;
  // Pixels where no surface was hit show the nearest surface pixel's value (sampled afresh each
  // frame), up to extendBorderPx from it, instead of black. Black there is an edge that never
  // moves, and an LK window that reaches it (an outer brow near the face prior's edge with the
  // CHM's cylinder, narrower than the face) locks onto it and reads no motion. Off: measured on
  // the training faces it lifts the still head's brows (brow raise 0.83 → 0.87) but costs the
  // moving head (error on moving points 2.38 → 2.58 % IOD, brow lowering 0.48 → 0.28), where
  // the streaks it draws move with the silhouette, not the skin (docs/cloning.md, "Issue 17").
  bool extendBorder = false;
  double extendBorderPx = 4;
  // The surface of the pixels off the face prior: the tracker's bare cylinder with its radius
  // × surfaceWidth, its front (the nose tip's depth) kept and its axis moved back, so its
  // silhouette is wider. The CHM's cylinder spans only the middle of the face: beside the
  // prior's edge at the temples no surface is hit and the pixels are black, an edge that never
  // moves, onto which the outer brows' LK windows lock. Only the stabilised frame's pixels
  // change: the pose and the motion transfer (paired with the tracker's surface) do not.
  // 1 (the bare cylinder): 1.6 lifts the still head's brows but costs the moving head, where
  // the background it shows moves by parallax (docs/cloning.md, session 10).
  double surfaceWidth = 1;
  // The pixels where no surface was hit show the `margin` image given to warp (the analyser's
  // neutral stabilised frame, whose such pixels are the neutral camera frame's at the same place)
  // instead of black. Off: on the training faces it lifts the still head's brow raise (0.83 →
  // 0.87) but halves the moving head's brow lowering (0.64 → 0.33) (docs/cloning.md, session 10).
  bool noSurfaceFromNeutral = false;
  bool noSurfaceAboveEyesOnly = false;  // trial: only the rows above the outer eye corners (the brows')
};

class StabilisedFace {
 public:
  // neutralPose: the tracker's pose at the neutral frame; faceBox: neutral image pixels;
  // neutralPoints: the feature points in the neutral image (extended order, NaN = absent),
  // used to fit `prior` (may be null: cylinder only). trackerModel: the surface the head
  // tracker's pose moves, when it is not `cylinder` (the CHM's cylinder with the face relief,
  // while the stabilised pixels off the prior stay on the bare cylinder): the motion transfer
  // pairs the prior with that surface, since the tracker's pose is a motion of it.
  StabilisedFace(const CylinderModel& cylinder, const HeadPose& neutralPose, const PinholeCamera& camera,
                 const cv::Rect2d& faceBox, const std::vector<cv::Point2f>& neutralPoints,
                 const FaceShapePrior* prior, const StabilisedFaceOptions& options = {},
                 const CylinderModel* trackerModel = nullptr);

  cv::Size size() const { return size_; }
  double scale() const { return scale_; }  // stabilised pixels per neutral image pixel
  cv::Point2f toStabilised(const cv::Point2f& neutralImagePx) const;
  cv::Point2f toNeutralImage(const cv::Point2f& stabilisedPx) const;
  // Head-frame point (mm) shown at a stabilised position (bilinear between the pixel points);
  // nothing where no surface was hit.
  std::optional<Eigen::Vector3d> headPoint(const cv::Point2f& stabilisedPx) const;
  // Where a head-frame point appears in an image taken at `pose`.
  cv::Point2f imagePoint(const Eigen::Vector3d& headPoint, const HeadPose& pose) const;

  // `grey` (8-bit, the camera's size) taken at `pose` → the stabilised image (CV_8U, size()).
  // Surface points that fall behind the camera or outside the image come out black. With
  // `fill` (a stabilised image, normally the neutral one), face-prior points hidden at this
  // pose by a nearer part of the face take fill's value instead (self-occlusion).
  // With `margin` (a stabilised image, normally the neutral one) and noSurfaceFromNeutral, the
  // pixels without a surface take margin's value.
  void warp(const cv::Mat& grey, const HeadPose& pose, cv::Mat& out, const cv::Mat* fill = nullptr,
            const cv::Mat* margin = nullptr) const;

  // The pose at which to warp for a tracker's pose of `cylinder` (the constructor's): the
  // face prior's motion that moves its texture as the tracker moved the cylinder's
  // (model_motion_transfer.h). The pose itself without the prior.
  HeadPose facePose(const HeadPose& trackerPose) const { return transfer_.facePose(trackerPose); }
  const ModelMotionTransfer& motionTransfer() const { return transfer_; }

  // CV_8U, size(): 255 where a surface was hit, 0 where not (the warp's black pixels).
  cv::Mat surfaceMask() const;
  bool usesShapePrior() const { return priorPixels_ > 0; }
  double priorFitRmsPx() const { return priorRmsPx_; }
  int priorPixels() const { return priorPixels_; }

 private:
  PinholeCamera cam_;
  cv::Size size_;
  double scale_ = 1;
  cv::Point2d origin_;  // neutral image position of stabilised pixel (0, 0)
  cv::Mat head_;        // CV_32FC3 head-frame points, NaN where invalid
  std::vector<int> validIdx_;  // row-major indices of the valid pixels (the warp's work list)
  std::vector<Eigen::Vector3f> validPts_;
  std::vector<int> noSurfaceIdx_;  // noSurfaceFromNeutral: row-major indices of the pixels without a surface
  std::vector<bool> onPrior_;  // per valid pixel: its point is on the face prior (not the cylinder)
  std::vector<std::pair<int, int>> borderFill_;  // (pixel with no surface, its nearest surface pixel): extendBorder
  Positions priorHead_;        // the placed prior's vertices, head frame (for the visibility test)
  Triangles priorTris_;
  ModelMotionTransfer transfer_;
  mutable cv::Mat mapX_, mapY_, zScratch_, zBuffer_;  // warp scratch (the warp runs on one thread)
  int priorPixels_ = 0;
  double priorRmsPx_ = 0;
};

}  // namespace fc
