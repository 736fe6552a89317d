#include "core/synth/expression_field.h"

#include "core/features/feature_points.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fc {
namespace {

using Local = Eigen::Matrix<double, Eigen::Dynamic, 3>;

double smoothstep(double e0, double e1, double t) {
  const double u = std::clamp((t - e0) / (e1 - e0), 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

double gauss(double d, double sigma) { return std::exp(-0.5 * d * d / (sigma * sigma)); }

double distXY(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).head<2>().norm(); }

// A curve over the face's x (a lid margin, a brow line): y and z interpolated linearly
// between the group's vertices, held constant past its ends.
class Profile {
 public:
  Profile(const Local& q, const std::vector<int>& idx) {
    for (int i : idx) pts_.push_back(q.row(i).transpose());
    std::sort(pts_.begin(), pts_.end(), [](const auto& a, const auto& b) { return a.x() < b.x(); });
  }
  Eigen::Vector2d at(double x) const {  // (y, z)
    if (x <= pts_.front().x()) return pts_.front().tail<2>();
    if (x >= pts_.back().x()) return pts_.back().tail<2>();
    const auto hi = std::lower_bound(pts_.begin(), pts_.end(), x, [](const auto& p, double v) { return p.x() < v; });
    const auto lo = hi - 1;
    const double span = hi->x() - lo->x();
    const double u = span > 0 ? (x - lo->x()) / span : 0;
    return (1 - u) * lo->tail<2>() + u * hi->tail<2>();
  }
  double minX() const { return pts_.front().x(); }
  double maxX() const { return pts_.back().x(); }

 private:
  std::vector<Eigen::Vector3d> pts_;
};

std::vector<int> joined(const FaceMeshLandmarks& lm, std::initializer_list<const char*> names) {
  std::vector<int> out;
  for (const char* n : names) {
    const auto& g = lm.group(n);
    out.insert(out.end(), g.begin(), g.end());
  }
  return out;
}

std::vector<char> mask(int n, const std::vector<int>& idx) {
  std::vector<char> m(size_t(n), 0);
  for (int i : idx) m[size_t(i)] = 1;
  return m;
}

// Landmark indices the field uses beyond the groups (MediaPipe FaceMesh numbering).
constexpr int kEyeOuterR = 33, kEyeOuterL = 263, kEyeInnerR = 133, kEyeInnerL = 362;
constexpr int kMouthCornerR = 61, kMouthCornerL = 291, kUpperLipInner = 13, kLowerLipInner = 14;
constexpr int kLowerLipCentre = 17, kNoseBottom = 2, kAlaR = 98, kAlaL = 327, kCheekR = 205, kCheekL = 425;
constexpr int kBrowInnerR = 107, kBrowInnerL = 336;

// Anatomical constants (IOD, face frame), named where they are chosen.
constexpr double kJawDrop = 0.30;           // lower-lip centre drop at strength 1
constexpr double kJawAxisBehindEyes = 0.90;   // jaw axis depth behind the outer eye corners
constexpr double kJawAxisAboveLips = 0.05;    // ... and height above the lip line
constexpr double kCornerJawShare = 0.45;     // how much of the jaw's motion the mouth corners take

}  // namespace

const std::vector<std::string>& ExpressionField::names() {
  static const std::vector<std::string> n{"jaw_open", "smile", "brow_raise", "brow_down", "pucker", "blink"};
  return n;
}

ExpressionField::ExpressionField(const Positions& rest, const FaceMeshLandmarks& lm) : lm_(lm) {
  if (rest.rows() < kFaceMeshVertexCount)
    throw std::invalid_argument("ExpressionField: needs a 468-vertex FaceMesh face, got " +
                                std::to_string(rest.rows()) + " vertices");
  rest_ = rest.topRows(kFaceMeshVertexCount);
  const int n = kFaceMeshVertexCount;
  const Eigen::Vector3d r = rest_.row(kEyeOuterR).transpose(), l = rest_.row(kEyeOuterL).transpose();
  iod_ = (l - r).norm();
  if (!(iod_ > 0)) throw std::invalid_argument("ExpressionField: the outer eye corners coincide");
  // Face frame: x along the eyes (a tilted face keeps face-relative expressions), z the
  // mesh's forward made orthogonal to it, y up.
  const Eigen::Vector3d ex = (l - r) / iod_;
  const Eigen::Vector3d ez = (Eigen::Vector3d::UnitZ() - ex.z() * ex).normalized();
  axes_.col(0) = ex;
  axes_.col(1) = ez.cross(ex);
  axes_.col(2) = ez;
  origin_ = 0.5 * (r + l);
  local_ = ((rest_.rowwise() - origin_.transpose()) * axes_) / iod_;
  const Local& q = local_;

  upperLip_ = mask(n, joined(lm, {"lipsUpperOuter", "lipsUpperInner", "lipsUpperSemiOuter", "lipsUpperSemiInner"}));
  lowerLip_ = mask(n, joined(lm, {"lipsLowerOuter", "lipsLowerInner", "lipsLowerSemiOuter", "lipsLowerSemiInner"}));
  for (int i = 0; i < n; ++i)
    if (lowerLip_[size_t(i)]) upperLip_[size_t(i)] = 0;  // corners: listed once, in the lower lip
  brow_ = mask(n, joined(lm, {"rightEyebrowUpper", "rightEyebrowLower", "leftEyebrowUpper", "leftEyebrowLower"}));

  mouthX_ = 0.5 * (q(kMouthCornerR, 0) + q(kMouthCornerL, 0));
  mouthHalfWidth_ = 0.5 * std::abs(q(kMouthCornerL, 0) - q(kMouthCornerR, 0));
  lipLineY_ = 0.5 * (q(kUpperLipInner, 1) + q(kLowerLipInner, 1));
  jawPivotY_ = lipLineY_ + kJawAxisAboveLips;
  jawPivotZ_ = 0.5 * (q(kEyeOuterR, 2) + q(kEyeOuterL, 2)) - kJawAxisBehindEyes;

  // Jaw share: lips by their group (the corners blend), other skin by a smooth band about a
  // line that runs along the lip line between the corners and rises over the cheeks toward
  // the jaw axis; the band widens sideways so the cheeks stretch instead of tearing.
  const double c = mouthHalfWidth_;
  const double cheekRise = std::max(0.2, (q(kNoseBottom, 1) - lipLineY_) / 0.35);
  const Profile upperOuter(q, lm.group("lipsUpperOuter"));
  jawWeight_.assign(size_t(n), 0);
  lipLift_.assign(size_t(n), 0);
  for (int i = 0; i < n; ++i) {
    const double dx = std::abs(q(i, 0) - mouthX_), lateral = std::max(0.0, dx - c);
    const double cornerShare = smoothstep(0.6 * c, c, dx);
    const double band = 0.05 + 0.3 * lateral;
    const double line = lipLineY_ + cheekRise * lateral;
    double w = 1 - smoothstep(-band, band, q(i, 1) - line);
    if (lowerLip_[size_t(i)]) w = 1 + (kCornerJawShare - 1) * cornerShare;
    if (upperLip_[size_t(i)]) w = kCornerJawShare * cornerShare;
    jawWeight_[size_t(i)] = w;
    // Upper-lip lift share: the lip itself, and the skin just above it (σ-like 0.06 IOD).
    const double fade = 1 - smoothstep(0.5 * c, c, dx);
    if (upperLip_[size_t(i)]) {
      lipLift_[size_t(i)] = fade;
    } else if (!lowerLip_[size_t(i)] && q(i, 1) > lipLineY_) {
      const double above = std::max(0.0, q(i, 1) - upperOuter.at(q(i, 0)).x());
      lipLift_[size_t(i)] = fade * std::exp(-(above / 0.06) * (above / 0.06));
    }
  }

  // Lower-face expressions stop below the lower eyelids: 1 up to 0.12 IOD under the lid
  // margin, 0 from 0.02 IOD under it (the eye corners and lids never move with the mouth).
  const Profile lowerLids(q, joined(lm, {"rightEyeLower0", "leftEyeLower0"}));
  eyeMask_.assign(size_t(n), 0);
  for (int i = 0; i < n; ++i) {
    const double lid = lowerLids.at(q(i, 0)).x();
    eyeMask_[size_t(i)] = 1 - smoothstep(lid - 0.12, lid - 0.02, q(i, 1));
  }
}

double ExpressionField::surfaceDepth(double x, double y) const {
  constexpr double kSigma = 0.035;
  double sw = 0, sz = 0, best = 1e300, nearestZ = 0;
  for (Eigen::Index j = 0; j < local_.rows(); ++j) {
    const double dx = local_(j, 0) - x, dy = local_(j, 1) - y, r2 = dx * dx + dy * dy;
    if (r2 < best) best = r2, nearestZ = local_(j, 2);
    if (r2 > 9 * kSigma * kSigma) continue;
    const double w = std::exp(-0.5 * r2 / (kSigma * kSigma));
    sw += w;
    sz += w * local_(j, 2);
  }
  return sw > 1e-9 ? sz / sw : nearestZ;
}

Positions ExpressionField::toMesh(const Local& d) const { return (d * axes_.transpose()) * iod_; }

Positions ExpressionField::jawOpen(double s) const {
  // Angle so the lower-lip centre drops exactly kJawDrop·s: with (a, b) its offset from the
  // axis, y after a turn by θ is R0·cos(θ + φ), φ = atan2(b, a).
  const double a = local_(kLowerLipCentre, 1) - jawPivotY_, b = local_(kLowerLipCentre, 2) - jawPivotZ_;
  const double r0 = std::hypot(a, b), phi = std::atan2(b, a);
  const double theta = std::acos(std::clamp((a - kJawDrop * s) / r0, -1.0, 1.0)) - phi;
  const double ct = std::cos(theta), st = std::sin(theta);
  const Eigen::Vector3d cornerR = local_.row(kMouthCornerR).transpose(), cornerL = local_.row(kMouthCornerL).transpose();
  Local d = Local::Zero(local_.rows(), 3);
  for (Eigen::Index i = 0; i < local_.rows(); ++i) {
    const double y = local_(i, 1) - jawPivotY_, z = local_(i, 2) - jawPivotZ_;
    const double w = jawWeight_[size_t(i)];
    d(i, 1) = w * (y * ct - z * st - y) + 0.025 * s * lipLift_[size_t(i)];
    d(i, 2) = w * (y * st + z * ct - z);
    const Eigen::Vector3d p = local_.row(i).transpose();
    const double toCorner = std::min(distXY(p, cornerR), distXY(p, cornerL));
    d(i, 0) = -(p.x() > mouthX_ ? 1 : -1) * 0.02 * s * gauss(toCorner, 0.08);
  }
  return toMesh(d);
}

Positions ExpressionField::smile(double s) const {
  const double c = mouthHalfWidth_;
  Local d = Local::Zero(local_.rows(), 3);
  Eigen::Matrix<double, Eigen::Dynamic, 2> pull = Eigen::Matrix<double, Eigen::Dynamic, 2>::Zero(local_.rows(), 2);
  struct Side { int corner, ala, cheek; double sign; };
  for (const Side side : {Side{kMouthCornerR, kAlaR, kCheekR, -1.0}, Side{kMouthCornerL, kAlaL, kCheekL, 1.0}}) {
    const Eigen::Vector3d k = local_.row(side.corner).transpose(), ala = local_.row(side.ala).transpose();
    const Eigen::Vector3d cheek = local_.row(side.cheek).transpose();
    const Eigen::Vector2d move(side.sign * 0.06 * s, 0.05 * s);
    const Eigen::Vector2d seg = (ala - k).head<2>();
    for (Eigen::Index i = 0; i < local_.rows(); ++i) {
      const Eigen::Vector3d p = local_.row(i).transpose();
      const bool lip = upperLip_[size_t(i)] || lowerLip_[size_t(i)];
      double w;
      if (lip) {
        const double t = std::clamp(side.sign * (p.x() - mouthX_) / c, 0.0, 1.0);
        w = t * t;
      } else {
        // The corner's pull spreads over the cheek, and further along the nasolabial line.
        const double t = std::clamp((p - k).head<2>().dot(seg) / seg.squaredNorm(), 0.0, 1.0);
        const double toLine = ((p - k).head<2>() - t * seg).norm();
        w = std::max(gauss(distXY(p, k), 0.10), gauss(toLine, 0.05) * (1 - 0.7 * t));
        const double raise = gauss(distXY(p, cheek), 0.12) * eyeMask_[size_t(i)] * s;
        d.row(i) += Eigen::RowVector3d(side.sign * 0.01, 0.03, 0.015) * raise;
      }
      pull.row(i) += (w * eyeMask_[size_t(i)] * move).transpose();
    }
  }
  for (Eigen::Index i = 0; i < local_.rows(); ++i) {
    if (upperLip_[size_t(i)]) {
      const double u = std::abs(local_(i, 0) - mouthX_) / c;
      d(i, 1) += 0.01 * s * std::max(0.0, 1 - u * u);
    }
    if (pull.row(i).squaredNorm() == 0) continue;
    // Slide along the rest surface: the depth change is the surface's under the move.
    const double x = local_(i, 0), y = local_(i, 1);
    d(i, 0) += pull(i, 0);
    d(i, 1) += pull(i, 1);
    d(i, 2) += surfaceDepth(x + pull(i, 0), y + pull(i, 1)) - surfaceDepth(x, y);
  }
  return toMesh(d);
}

Positions ExpressionField::brows(double up, double inward) const {
  const Local& q = local_;
  const Profile browUpper(q, joined(lm_, {"rightEyebrowUpper", "leftEyebrowUpper"}));
  const Profile browLower(q, joined(lm_, {"rightEyebrowLower", "leftEyebrowLower"}));
  std::vector<int> lidIdx = joined(lm_, {"rightEyeUpper0", "leftEyeUpper0"});
  for (int i : {kEyeOuterR, kEyeInnerR, kEyeInnerL, kEyeOuterL}) lidIdx.push_back(i);
  const Profile lids(q, lidIdx);
  double browMeanY = 0;
  for (int i : joined(lm_, {"rightEyebrowUpper", "leftEyebrowUpper"})) browMeanY += q(i, 1);
  browMeanY /= double(joined(lm_, {"rightEyebrowUpper", "leftEyebrowUpper"}).size());
  const double forehead = std::max(0.05, q.col(1).maxCoeff() - browMeanY);
  const Eigen::Vector3d innerR = q.row(kBrowInnerR).transpose(), innerL = q.row(kBrowInnerL).transpose();
  Local d = Local::Zero(q.rows(), 3);
  for (Eigen::Index i = 0; i < q.rows(); ++i) {
    const Eigen::Vector3d p = q.row(i).transpose();
    const double lid = lids.at(p.x()).x(), bl = browLower.at(p.x()).x(), bu = browUpper.at(p.x()).x();
    double w = 0;
    if (brow_[size_t(i)]) w = 1;
    else if (p.y() >= bl) w = 1 - 0.6 * smoothstep(0, forehead, p.y() - bu);  // forehead skin, fading upward
    else if (p.y() > lid && bl > lid) w = smoothstep(0, 1, (p.y() - lid) / (bl - lid));  // stretched lid skin
    const double past = std::max({0.0, p.x() - browUpper.maxX(), browUpper.minX() - p.x()});
    w *= 1 - smoothstep(0, 0.12, past);
    if (w == 0) continue;
    const double dx = -(p.x() > 0 ? 1 : -1) * inward * w * gauss(std::min(distXY(p, innerR), distXY(p, innerL)), 0.07);
    const double dy = w * up;
    d(i, 0) = dx;
    d(i, 1) = dy;
    d(i, 2) = surfaceDepth(p.x() + dx, p.y() + dy) - surfaceDepth(p.x(), p.y());
  }
  return toMesh(d);
}

Positions ExpressionField::pucker(double s) const {
  std::vector<Eigen::Vector3d> contour;
  for (int i : joined(lm_, {"lipsUpperOuter", "lipsLowerOuter"})) contour.push_back(local_.row(i).transpose());
  const double narrow = 0.07 * s / mouthHalfWidth_;  // corners 0.07 IOD in
  Local d = Local::Zero(local_.rows(), 3);
  for (Eigen::Index i = 0; i < local_.rows(); ++i) {
    const Eigen::Vector3d p = local_.row(i).transpose();
    double w = 1;
    if (!upperLip_[size_t(i)] && !lowerLip_[size_t(i)]) {
      double dmin = 1e300;
      for (const auto& cpt : contour) dmin = std::min(dmin, distXY(p, cpt));
      w = gauss(dmin, 0.06) * eyeMask_[size_t(i)];
    }
    d(i, 0) = -narrow * (p.x() - mouthX_) * w;
    d(i, 2) = 0.06 * s * w;
  }
  return toMesh(d);
}

Positions ExpressionField::blink(double s) const {
  const Local& q = local_;
  const Profile browLower(q, joined(lm_, {"rightEyebrowLower", "leftEyebrowLower"}));
  Local d = Local::Zero(q.rows(), 3);
  struct Eye { const char* upper; const char* lower; int outer, inner; };
  for (const Eye eye : {Eye{"rightEyeUpper0", "rightEyeLower0", kEyeOuterR, kEyeInnerR},
                        Eye{"leftEyeUpper0", "leftEyeLower0", kEyeOuterL, kEyeInnerL}}) {
    std::vector<int> upperIdx = lm_.group(eye.upper);
    upperIdx.push_back(eye.outer);
    upperIdx.push_back(eye.inner);
    const Profile upper(q, upperIdx), lower(q, lm_.group(eye.lower));
    const std::vector<char> onUpper = mask(int(q.rows()), lm_.group(eye.upper));
    std::vector<char> onLower = mask(int(q.rows()), lm_.group(eye.lower));
    onLower[size_t(eye.outer)] = onLower[size_t(eye.inner)] = 0;  // the corners stay
    const double x0 = std::min(q(eye.outer, 0), q(eye.inner, 0)), x1 = std::max(q(eye.outer, 0), q(eye.inner, 0));
    for (Eigen::Index i = 0; i < q.rows(); ++i) {
      const double x = q(i, 0), y = q(i, 1);
      if (x <= x0 || x >= x1) continue;
      const Eigen::Vector2d u = upper.at(x), lo = lower.at(x);
      const Eigen::Vector2d meet = lo + 0.15 * (u - lo);  // where the lids close
      Eigen::Vector2d move = Eigen::Vector2d::Zero();
      if (onUpper[size_t(i)]) {
        move = meet - u;
      } else if (onLower[size_t(i)]) {
        move = meet - lo;
      } else if (y > u.x()) {
        const double span = browLower.at(x).x() - u.x();
        const double t = span > 0 ? (y - u.x()) / span : 1;
        if (t < 1) move = (1 - t) * (1 - t) * (meet - u);
      } else if (y < lo.x()) {
        const double t = (lo.x() - y) / 0.12;
        if (t < 1) move = (1 - t) * (1 - t) * (meet - lo);
      }
      d(i, 1) = s * move.x();
      d(i, 2) = s * move.y();
    }
  }
  return toMesh(d);
}

Positions ExpressionField::displacement(const std::string& name, double s) const {
  if (name == "jaw_open") return jawOpen(s);
  if (name == "smile") return smile(s);
  if (name == "brow_raise") return brows(0.075 * s, 0);
  if (name == "brow_down") return brows(-0.04 * s, 0.02 * s);
  if (name == "pucker") return pucker(s);
  if (name == "blink") return blink(s);
  throw std::invalid_argument("unknown expression '" + name +
                              "' (jaw_open, smile, brow_raise, brow_down, pucker, blink)");
}

Positions ExpressionField::displacement(const std::vector<ExpressionAmount>& amounts) const {
  Positions d = Positions::Zero(kFaceMeshVertexCount, 3);
  for (const auto& a : amounts)
    if (a.strength != 0) d += displacement(a.name, a.strength);
  return d;
}

Positions ExpressionField::deformed(const std::vector<ExpressionAmount>& amounts) const {
  return rest_ + displacement(amounts);
}

Eigen::Matrix<double, Eigen::Dynamic, 3> expressionFeatureTruth(const ExpressionField& field,
                                                                const std::vector<FeatureVertex>& features,
                                                                const std::vector<ExpressionAmount>& amounts) {
  const Positions d = field.displacement(amounts);
  Eigen::Matrix<double, Eigen::Dynamic, 3> t = Eigen::Matrix<double, Eigen::Dynamic, 3>::Zero(int(extendedFeaturePoints().size()), 3);
  for (const auto& f : features) {
    const auto k = findFeaturePoint(f.name);
    if (!k || f.vertex < 0 || f.vertex >= kFaceMeshVertexCount) continue;
    // Mesh → head frame is s·diag(1, −1, −1) after the centre; the scale s cancels in IOD.
    t.row(*k) << d(f.vertex, 0), -d(f.vertex, 1), -d(f.vertex, 2);
  }
  return t / field.interOcular();
}

}  // namespace fc
