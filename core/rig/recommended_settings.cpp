#include "core/rig/recommended_settings.h"

#include "core/features/feature_points.h"

namespace fc {

std::optional<double> eyeCornerDistance(const Rig& rig, const Positions& rest) {
  int a = -1, b = -1;
  for (const auto& c : rig.correspondences) {
    if (c.feature == kRightEyeOuter) a = c.vertex;
    if (c.feature == kLeftEyeOuter) b = c.vertex;
  }
  if (a < 0 || b < 0 || a >= rest.rows() || b >= rest.rows()) return std::nullopt;
  return (rest.row(a) - rest.row(b)).norm();
}

void applyRecommendedSettings(Rig& rig, const Positions& rest) {
  double eye = 0;
  if (auto d = eyeCornerDistance(rig, rest); d && *d > 0) {
    eye = *d;
  } else if (rest.rows() > 0) {
    const Eigen::RowVector3d extent = rest.colwise().maxCoeff() - rest.colwise().minCoeff();
    eye = 0.45 * extent.norm();
  }
  if (!(eye > 0)) eye = 1.0;
  rig.widthRule = WidthRule::Constant;
  rig.widthOptions.constantSigma = kRecommendedSigmaPerEyeDistance * eye;
  rig.clustering.influenceRadius = kRecommendedInfluencePerEyeDistance * eye;
}

}  // namespace fc
