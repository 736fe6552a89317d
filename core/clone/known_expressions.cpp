#include "core/clone/known_expressions.h"

#include "core/features/feature_points.h"

#include <algorithm>
#include <stdexcept>

namespace fc {
namespace {

// Extended feature indices (core/features order).
enum : int {
  kBrowOuterR = 0, kBrowInnerR = 1, kBrowInnerL = 2, kBrowOuterL = 3,
  kMouthR = 8, kUpperLip = 9, kMouthL = 10, kLowerLip = 11,
  kUpperLidR = 12, kUpperLidL = 13, kLowerLidR = 14, kLowerLidL = 15,
};

int vertexOf(const Rig& rig, int feature) {
  for (const auto& c : rig.correspondences)
    if (c.feature == feature) return c.vertex;
  return -1;
}

}  // namespace

FeatureTable zeroFeatureTable() { return FeatureTable::Zero(int(extendedFeaturePoints().size()), 3); }

const std::vector<std::string>& knownExpressionNames() {
  static const std::vector<std::string> n{"smile", "mouth_open", "brow_raise", "blink"};
  return n;
}

double rigInterOcular(const Rig& rig, const Positions& rest) {
  const int a = vertexOf(rig, kRightEyeOuter), b = vertexOf(rig, kLeftEyeOuter);
  if (a < 0 || b < 0) throw std::invalid_argument("rig has no outer eye corners (3.12, 3.7)");
  return (rest.row(a) - rest.row(b)).norm();
}

FeatureTable knownExpression(const std::string& name, const Rig& rig, const Positions& rest, double strength) {
  const double iod = rigInterOcular(rig, rest) * strength;
  FeatureTable d = zeroFeatureTable();
  // Mesh frame: +x toward the subject's left, +y up, +z out of the face. Amounts are what a
  // clearly visible but natural expression does, in IODs (anthropometric order of magnitude).
  if (name == "smile") {
    d.row(kMouthR) << -0.06 * iod, 0.05 * iod, 0;
    d.row(kMouthL) << 0.06 * iod, 0.05 * iod, 0;
    d.row(kUpperLip) << 0, 0.01 * iod, 0;
  } else if (name == "mouth_open") {
    d.row(kLowerLip) << 0, -0.16 * iod, 0;
    d.row(kUpperLip) << 0, 0.02 * iod, 0;
    d.row(kMouthR) << 0.015 * iod, -0.04 * iod, 0;
    d.row(kMouthL) << -0.015 * iod, -0.04 * iod, 0;
  } else if (name == "brow_raise") {
    for (int f : {kBrowOuterR, kBrowInnerR, kBrowInnerL, kBrowOuterL}) d.row(f) << 0, 0.08 * iod, 0;
  } else if (name == "blink") {
    // Upper lid comes down most of the way to the lower lid (the lid gap of this rig).
    for (auto [up, low] : {std::pair{kUpperLidR, kLowerLidR}, std::pair{kUpperLidL, kLowerLidL}}) {
      const int vu = vertexOf(rig, up), vl = vertexOf(rig, low);
      if (vu < 0 || vl < 0) continue;
      const double gap = rest(vu, 1) - rest(vl, 1);
      d.row(up) << 0, -0.8 * gap * strength, 0;
      d.row(low) << 0, 0.1 * gap * strength, 0;
    }
  } else {
    throw std::invalid_argument("unknown expression '" + name + "' (smile, mouth_open, brow_raise, blink)");
  }
  return d;
}

FeatureDisplacements rigDisplacements(const Rig& rig, const FeatureTable& perFeature) {
  FeatureDisplacements out = FeatureDisplacements::Zero(rig.featureCount(), 3);
  for (int k = 0; k < rig.featureCount(); ++k) {
    const int f = rig.correspondences[size_t(k)].feature;
    if (f >= 0 && f < perFeature.rows()) out.row(k) = perFeature.row(f);
  }
  return out;
}

ExpressionTimeline::ExpressionTimeline(const Rig& rig, const Positions& rest, std::vector<ExpressionSegment> segments)
    : segments_(std::move(segments)) {
  for (const auto& s : segments_) full_.push_back(knownExpression(s.name, rig, rest, 1.0));
}

double segmentEnvelope(const ExpressionSegment& s, int frame) {
  const double u = double(frame - s.startFrame) / std::max(1, s.frames);  // 0..1 across the segment
  if (u < 0 || u > 1) return 0;
  const double env = std::min({1.0, 3 * u, 3 * (1 - u)});
  return env * env * (3 - 2 * env);  // smoothstep: no velocity jump at the ends of the ramps
}

FeatureTable ExpressionTimeline::at(int frame) const {
  FeatureTable d = zeroFeatureTable();
  for (size_t i = 0; i < segments_.size(); ++i) {
    const double env = segmentEnvelope(segments_[i], frame);
    if (env > 0) d += full_[i] * (env * segments_[i].strength);
  }
  return d;
}

}  // namespace fc
