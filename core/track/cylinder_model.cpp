#include "core/track/cylinder_model.h"

#include <algorithm>
#include <cmath>

namespace fc {

Eigen::Vector3d CylinderModel::surfacePoint(double theta, double y) const {
  const double b = verticalSemiAxis;
  const double rho = b > 0 ? radius * std::sqrt(std::max(0.0, 1 - (y * y) / (b * b))) : radius;
  return {rho * std::sin(theta), y, -rho * std::cos(theta)};
}

Eigen::Vector3d CylinderModel::normalAt(const Eigen::Vector3d& p) const {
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
                                                     double v) const {
  // Work in the head frame, where the cylinder is x² + z² = r²: the camera centre and the
  // pixel's ray are moved there by the inverse pose.
  const Eigen::Vector3d& o = hc.centre;
  const Eigen::Vector3d d = hc.rt * Eigen::Vector3d((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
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
