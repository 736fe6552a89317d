#pragma once
// Gauss–Newton registration of a cylinder template to a new frame (paper eqs. 1, 2, 5):
// find the head pose at which the template's cylinder points, projected into the frame,
// look like the template. Coarse to fine over the pyramid; IRLS weights at every
// iteration; a gain/offset normalisation so global lighting changes do not bias the pose, and
// optionally a shading field (shading_field.h) for a light that moves across the face.

#include "core/track/cylinder_template.h"
#include "core/track/shading_field.h"

namespace fc {

struct RegistrationOptions {
  int maxIterations = 8;           // per level
  double stepTolRad = 5e-4;        // converged when the rotation step is below this (0.03°) …
  double stepTolMm = 0.1;          // … and the translation step below this (2e-4 … 1e-3 rad gave
                                   // the same accuracy on the synthetic cases, so the cheaper one)
  double minFacing = 0.2;          // points turned further from the camera are dropped
  double tukeyC = 4.685;           // in units of the robust scale
  double sigmaFloor = 2.0;         // grey levels
  // The MAD breaks down when outliers approach half the points (a large occluder): the
  // scale is then capped here, unless that would leave fewer than minInlierShare of the
  // points with weight (a large motion at the start of a level, where all residuals are big).
  double sigmaCeiling = 8.0;
  double minInlierShare = 0.3;
  double inlierResidual = 16.0;    // grey levels: |r| below this counts toward quality
  int finestLevel = 0;
  int coarsestLevel = 99;          // clipped to the pyramid
  // A shading field on top of the global gain/offset (shading_field.h): a light that moves
  // across the face changes each point's brightness by a factor linear in its normal.
  ShadingFieldOptions shading;
};

struct RegistrationResult {
  HeadPose pose;
  double quality = 0;         // fraction of visible points with |r| < inlierResidual (finest level)
  double visibleFraction = 0; // visible points / template points (finest level)
  double robustSigma = 0;     // final robust residual scale, grey levels
  int iterations = 0;         // over all levels
  // Level-0 pixels of the finest-level points judged outliers at the final pose (|r| above
  // both inlierResidual and the Tukey cut-off): where an occluder is, so the next template
  // can leave it out.
  std::vector<cv::Point2f> outlierPixels;
};

RegistrationResult registerTemplate(const CylinderTemplate& tpl, const TrackingPyramid& frame,
                                    const HeadPose& start, const RegistrationOptions& opt = {});

}  // namespace fc
