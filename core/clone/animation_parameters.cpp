#include "core/clone/animation_parameters.h"

#include "core/features/feature_points.h"

#include <cmath>
#include <stdexcept>

namespace fc {

double faceInterOcularMm(const StabilisedFace& face, const std::vector<cv::Point2f>& neutral) {
  if (int(neutral.size()) <= kLeftEyeOuter) throw std::invalid_argument("no outer eye corners to normalise by");
  const auto a = face.headPoint(neutral[size_t(kRightEyeOuter)]);
  const auto b = face.headPoint(neutral[size_t(kLeftEyeOuter)]);
  if (!a || !b) throw std::invalid_argument("outer eye corners are off the face surface");
  const double d = (*a - *b).norm();
  if (!(d > 0)) throw std::invalid_argument("outer eye corners coincide");
  return d;
}

FeatureTable expressionDisplacements(const StabilisedFace& face, const std::vector<cv::Point2f>& neutral,
                                     const std::vector<TrackedPoint>& current, double iodMm,
                                     std::vector<bool>* measured) {
  FeatureTable dv = zeroFeatureTable();
  if (measured) measured->assign(size_t(dv.rows()), false);
  for (size_t f = 0; f < neutral.size() && f < current.size() && int(f) < dv.rows(); ++f) {
    if (!std::isfinite(neutral[f].x)) continue;
    const auto vf = face.headPoint(neutral[f]);             // v_f = (T0·R0)⁻¹·v_0
    const auto vp = face.headPoint(current[f].position);    // (T·R)⁻¹·v_p
    if (!vf || !vp) continue;
    dv.row(int(f)) = ((*vp - *vf) / iodMm).transpose();
    if (measured) (*measured)[f] = true;
  }
  return dv;
}

FeatureTable NeutralCalibration::apply(const FeatureTable& raw) {
  if (offset_.rows() != raw.rows()) offset_ = FeatureTable::Zero(raw.rows(), 3);
  if (seen_ < frames_) {
    ++seen_;
    offset_ += (raw - offset_) / double(seen_);  // running mean
  }
  return raw - offset_;
}

}  // namespace fc
