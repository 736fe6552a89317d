#pragma once
// The animation parameters δv (paper §4, eq. 13–16). With v_0 the neutral feature positions
// and v_p the current ones, v_p = T·R·(v_f + δv), so δv = (T·R)⁻¹·v_p − v_f with
// v_f = (T_0·R_0)⁻¹·v_0. In the stabilised frame (stabilised_face.h) both terms are head
// points: v_f is the head point under the feature's neutral stabilised position and
// (T·R)⁻¹·v_p the head point under its tracked one, so δv is their difference, in head-frame
// millimetres (x right, y down, z away from the camera). It is then divided by the face's
// inter-ocular distance (outer eye corners 3.12–3.7 at neutral), which removes the metric
// scale the tracker had to assume, and is what ClonedFrame carries: δv in IODs.
//
// Neutral calibration: the first frames are the user's rest face. Their mean δv (not zero
// in practice: LK's sub-pixel bias, a face not quite at rest) becomes the offset subtracted
// from every later δv, i.e. v_f is re-estimated as the mean neutral position.

#include "core/clone/feature_tracker.h"
#include "core/clone/known_expressions.h"
#include "core/clone/stabilised_face.h"

#include <vector>

namespace fc {

struct ExpressionParameters {
  FeatureTable dv;                // δv per extended feature, head frame, in IODs (rows of absent points: 0)
  std::vector<float> confidence;  // per extended feature (0 = absent or not trusted)
};

// eq. 16 on the stabilised frame. neutral/current: stabilised positions per extended
// feature (NaN = absent); interOcularMm: the face's IOD in head millimetres. measured
// (optional): per feature, whether its row was measured (both positions found a head point);
// the others are left at zero.
FeatureTable expressionDisplacements(const StabilisedFace& face, const std::vector<cv::Point2f>& neutral,
                                     const std::vector<TrackedPoint>& current, double interOcularMm,
                                     std::vector<bool>* measured = nullptr);

// Head-frame distance between the outer eye corners at neutral (throws std::invalid_argument
// if either is absent or off the surface).
double faceInterOcularMm(const StabilisedFace& face, const std::vector<cv::Point2f>& neutral);

class NeutralCalibration {
 public:
  explicit NeutralCalibration(int frames = 10) : frames_(frames) {}
  // Feeds one raw δv; returns δv minus the current offset. During calibration the offset is
  // the running mean so far (so the output already hovers at zero).
  FeatureTable apply(const FeatureTable& raw);
  bool calibrating() const { return seen_ < frames_; }
  void restart() { seen_ = 0; }
  void setFrames(int frames) { frames_ = frames; }
  const FeatureTable& offset() const { return offset_; }

 private:
  int frames_;
  int seen_ = 0;
  FeatureTable offset_ = zeroFeatureTable();
};

}  // namespace fc
