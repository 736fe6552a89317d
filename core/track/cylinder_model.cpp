#include "core/track/cylinder_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fc {

Eigen::Vector3d CylinderModel::surfacePoint(double theta, double y) const {
  if (relief) {
    const double rho = radius * (1 + relief->at(theta, y / halfHeight));
    return {rho * std::sin(theta), y, -rho * std::cos(theta)};
  }
  const double b = verticalSemiAxis;
  const double rho = b > 0 ? radius * std::sqrt(std::max(0.0, 1 - (y * y) / (b * b))) : radius;
  return {rho * std::sin(theta), y, -rho * std::cos(theta)};
}

Eigen::Vector3d CylinderModel::normalAt(const Eigen::Vector3d& p) const {
  if (relief) {
    // Gradient of F = ρ − radius·(1 + h(θ, y / halfHeight)), ρ = √(x² + z²), θ = atan2(x, −z):
    // ∇ρ = (x, 0, z)/ρ, ∇θ = (−z, 0, x)/ρ², ∇η = (0, 1, 0)/halfHeight.
    const double rho2 = std::max(1e-12, p.x() * p.x() + p.z() * p.z()), rho = std::sqrt(rho2);
    double ht = 0, he = 0;
    relief->gradient(std::atan2(p.x(), -p.z()), p.y() / halfHeight, ht, he);
    return Eigen::Vector3d(p.x() / rho + radius * ht * p.z() / rho2, -radius * he / halfHeight,
                           p.z() / rho - radius * ht * p.x() / rho2)
        .normalized();
  }
  const double b = verticalSemiAxis;
  const double ny = b > 0 ? p.y() * radius * radius / (b * b) : 0.0;  // gradient of the implicit surface
  return Eigen::Vector3d(p.x(), ny, p.z()).normalized();
}

CylinderModel::HeadFrameCamera CylinderModel::headFrameCamera(const HeadPose& pose) {
  HeadFrameCamera hc;
  hc.rt = pose.R().transpose();
  hc.centre = -(hc.rt * pose.translation);
  return hc;
}

std::optional<Eigen::Vector3d> CylinderModel::rayHit(const HeadPose& pose, const PinholeCamera& cam,
                                                     double u, double v) const {
  return rayHit(headFrameCamera(pose), cam, u, v);
}

std::optional<Eigen::Vector3d> CylinderModel::rayHit(const HeadFrameCamera& hc, const PinholeCamera& cam, double u,
                                                     double v, double* hint) const {
  // Work in the head frame, where the cylinder is x² + z² = r²: the camera centre and the
  // pixel's ray are moved there by the inverse pose.
  const Eigen::Vector3d& o = hc.centre;
  const Eigen::Vector3d d = hc.rt * Eigen::Vector3d((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
  if (relief) return reliefHit(o, d, hint);
  // Ellipsoid: squash y by radius/b and it is the sphere of the radius; cylinder: drop y.
  const double ky = verticalSemiAxis > 0 ? radius / verticalSemiAxis : 0.0;
  const double a = d.x() * d.x() + ky * ky * d.y() * d.y() + d.z() * d.z();
  const double b = 2 * (o.x() * d.x() + ky * ky * o.y() * d.y() + o.z() * d.z());
  const double c = o.x() * o.x() + ky * ky * o.y() * o.y() + o.z() * o.z() - radius * radius;
  const double disc = b * b - 4 * a * c;
  if (a < 1e-12 || disc < 0) return std::nullopt;
  const double s = (-b - std::sqrt(disc)) / (2 * a);  // nearer of the two hits
  if (s <= 0) return std::nullopt;
  const Eigen::Vector3d p = o + s * d;
  if (std::abs(p.y()) > halfHeight) return std::nullopt;
  return p;
}

std::optional<Eigen::Vector3d> CylinderModel::reliefHit(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                                        double* hint) const {
  // The relief is no quadric: enter the cylinder that encloses it (radius at its highest
  // offset), march along the ray until it is inside the surface, then refine between the
  // last point outside and the first inside. Each step is 0.7 × the radial gap to the
  // surface (the ray's radius falls by at most |d| per unit of s), at least 1 % of the
  // radius: far from the face the ray strides, near it it creeps. A neighbouring ray's hit
  // (`hint`, a template's pixels are cast row by row) starts the march just before it.
  const double outer = radius * (1 + std::max(0.0, double(relief->maxOffset))) + 1e-9;
  const double a = d.x() * d.x() + d.z() * d.z();
  const double b = 2 * (o.x() * d.x() + o.z() * d.z());
  const double c = o.x() * o.x() + o.z() * o.z() - outer * outer;
  const double disc = b * b - 4 * a * c;
  const auto miss = [&]() -> std::optional<Eigen::Vector3d> {
    if (hint) *hint = std::numeric_limits<double>::quiet_NaN();
    return std::nullopt;
  };
  if (a < 1e-12 || disc < 0) return miss();
  const double s1 = (-b + std::sqrt(disc)) / (2 * a);
  const double entry = std::max(0.0, (-b - std::sqrt(disc)) / (2 * a));
  if (s1 <= entry) return miss();
  // Radial gap of the ray's point at t above the surface (< 0: inside).
  const double invH = 1 / halfHeight;
  const auto gap = [&](double t) {
    const Eigen::Vector3d p = o + t * d;
    const double rho = std::sqrt(p.x() * p.x() + p.z() * p.z());
    return rho - radius * (1 + relief->at(std::atan2(p.x(), -p.z()), p.y() * invH));
  };
  const double invLength = 1 / d.norm(), minStep = 0.01 * radius * invLength;
  double s = entry;
  double g = 0;
  if (hint && std::isfinite(*hint)) {
    const double back = std::clamp(*hint - 3 * minStep, entry, s1);
    const double gb = gap(back);
    if (gb > 0) s = back, g = gb;
    else g = gap(s);
  } else {
    g = gap(s);
  }
  double prev = s, gPrev = g;
  for (int i = 0; g > 0; ++i) {
    if (i == 200 || s > s1) return miss();
    prev = s, gPrev = g;
    s += std::max(0.7 * g * invLength, minStep);
    g = gap(s);
  }
  // Regula falsi between the last point outside (gPrev > 0) and the first inside (g ≤ 0):
  // the gap is nearly linear over one step, two rounds bring the hit within 0.01 mm.
  for (int i = 0; i < 2 && gPrev - g > 1e-12; ++i) {
    const double m = s - g * (s - prev) / (g - gPrev);
    const double gm = gap(m);
    if (gm > 0) prev = m, gPrev = gm;
    else s = m, g = gm;
  }
  const double hit = std::abs(gPrev) < std::abs(g) ? prev : s;
  const Eigen::Vector3d p = o + hit * d;
  if (std::abs(p.y()) > halfHeight) return miss();
  if (hint) *hint = hit;
  return p;
}

double CylinderModel::facing(const HeadPose& pose, const Eigen::Vector3d& p) const {
  return facing(headFrameCamera(pose), p);
}

double CylinderModel::facing(const HeadFrameCamera& hc, const Eigen::Vector3d& p) const {
  return normalAt(p).dot((hc.centre - p).normalized());
}

CylinderFit fitCylinderToFaceBox(const cv::Rect2d& detectedBox, const PinholeCamera& cam, double faceWidthMm,
                                 double verticalCurvature, double boxWidthShare) {
  CylinderFit fit;
  // The cylinder spans the central share of the detector's box (its margins are background
  // or the face's receding sides); the height is the box's.
  const double share = std::clamp(boxWidthShare, 0.1, 1.0);
  cv::Rect2d box = detectedBox;
  box.x += 0.5 * (1 - share) * box.width;
  box.width *= share;
  const double r = faceWidthMm / 2;
  fit.cylinder.radius = r;
  // The silhouette of a cylinder of radius r whose axis is D away subtends 2·asin(r/D) in
  // the horizontal plane: make it the angle between the rays through the box's left and
  // right edges, with the axis on their bisector (exact for a box off the optical axis too).
  const double left = std::atan((box.x - cam.cx) / cam.fx);
  const double right = std::atan((box.x + box.width - cam.cx) / cam.fx);
  const double distance = r / std::sin(0.5 * (right - left));
  const double bearing = 0.5 * (left + right);
  const double z = distance * std::cos(bearing);
  // Vertically, the box centre is the face's centre seen at the cylinder's front (z − r).
  const double front = z - r;
  fit.pose.translation = {distance * std::sin(bearing), (box.y + box.height / 2 - cam.cy) * front / cam.fy, z};
  fit.cylinder.halfHeight = 0.5 * box.height * front / cam.fy;
  if (verticalCurvature > 0) fit.cylinder.verticalSemiAxis = verticalCurvature * fit.cylinder.halfHeight;
  return fit;
}

}  // namespace fc
