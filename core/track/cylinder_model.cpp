#include "core/track/cylinder_model.h"

#include <cmath>

namespace fc {

Eigen::Vector3d CylinderModel::surfacePoint(double theta, double y) const {
  return {radius * std::sin(theta), y, -radius * std::cos(theta)};
}

Eigen::Vector3d CylinderModel::normalAt(const Eigen::Vector3d& p) const {
  return Eigen::Vector3d(p.x(), 0, p.z()).normalized();
}

std::optional<Eigen::Vector3d> CylinderModel::rayHit(const HeadPose& pose, const PinholeCamera& cam,
                                                     double u, double v) const {
  // Work in the head frame, where the cylinder is x² + z² = r²: the camera centre and the
  // pixel's ray are moved there by the inverse pose.
  const Eigen::Matrix3d rt = pose.R().transpose();
  const Eigen::Vector3d o = -(rt * pose.translation);
  const Eigen::Vector3d d = rt * Eigen::Vector3d((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
  const double a = d.x() * d.x() + d.z() * d.z();
  const double b = 2 * (o.x() * d.x() + o.z() * d.z());
  const double c = o.x() * o.x() + o.z() * o.z() - radius * radius;
  const double disc = b * b - 4 * a * c;
  if (a < 1e-12 || disc < 0) return std::nullopt;
  const double s = (-b - std::sqrt(disc)) / (2 * a);  // nearer of the two hits
  if (s <= 0) return std::nullopt;
  const Eigen::Vector3d p = o + s * d;
  if (std::abs(p.y()) > halfHeight) return std::nullopt;
  return p;
}

double CylinderModel::facing(const HeadPose& pose, const Eigen::Vector3d& p) const {
  const Eigen::Vector3d cameraInHead = -(pose.R().transpose() * pose.translation);
  return normalAt(p).dot((cameraInHead - p).normalized());
}

CylinderFit fitCylinderToFaceBox(const cv::Rect2d& box, const PinholeCamera& cam, double faceWidthMm) {
  CylinderFit fit;
  const double r = faceWidthMm / 2;
  fit.cylinder.radius = r;
  // The silhouette of a cylinder of radius r at distance D subtends 2·asin(r/D); make it
  // subtend the box width.
  const double halfAngle = std::atan(box.width / (2 * cam.fx));
  const double distance = r / std::sin(halfAngle);
  const double bu = box.x + box.width / 2, bv = box.y + box.height / 2;
  const Eigen::Vector3d ray = Eigen::Vector3d((bu - cam.cx) / cam.fx, (bv - cam.cy) / cam.fy, 1).normalized();
  fit.pose.translation = distance * ray;
  // The box height measured at the face surface (the cylinder's front, D − r away).
  fit.cylinder.halfHeight = 0.5 * box.height * (fit.pose.translation.z() - r) / cam.fy;
  return fit;
}

}  // namespace fc
