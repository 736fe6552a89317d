#pragma once
// The feature-point mean shape: where the 16 points (fc::extendedFeaturePoints() order) sit
// inside a detector's face box, in box units ((x − left)/width, (y − top)/height), plus where
// the eye cascade's eye centres sit in the same units (stage 2 of initFeaturePoints aligns
// these to the eyes it finds).

#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

namespace fc {

struct MeanShape {
  std::vector<cv::Point2f> points;  // 16, box units
  cv::Point2f eyeRight{0.31f, 0.40f}, eyeLeft{0.69f, 0.40f};  // eye-cascade centres, box units
  int faces = 0;  // how many annotated faces it was averaged over (0 = textbook proportions)

  // Textbook proportions (eyes on the box's 0.4 line, inner corners one eye-width apart,
  // mouth corners under the pupils, brows a quarter eye-distance above the eyes), used when
  // no calibrated shape is available.
  static MeanShape standardProportions();

  // resources/detect/mean_shape.yml if present, else standardProportions(). Cached.
  static const MeanShape& current();

  void save(const std::filesystem::path& file) const;
  static MeanShape load(const std::filesystem::path& file);  // throws DetectError
};

// Faces are left-right symmetric on average: each point averaged with its mirror partner's
// reflection x → mirrorX − x (extendedFeaturePoints() order and mirror pairs). Halves the
// calibration noise of a few faces and makes a mirrored photo give mirrored points.
// mirrorX: twice the symmetry axis' x (1 in box units, 0 in units centred on the face).
std::vector<cv::Point2f> symmetrisedLeftRight(const std::vector<cv::Point2f>& points, float mirrorX);

}  // namespace fc
