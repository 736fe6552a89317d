#include "core/autorig/surface_pick.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fc {

SurfacePicker::SurfacePicker(const SyntheticHead& head, const HeadPose& pose, const PinholeCamera& camera)
    : head_(head), pose_(pose), camera_(camera), cam_(head.cameraVertices(nullptr, pose)) {
  const Triangles& t = head.triangles();
  const ImagePoints p = head.projectVertices(nullptr, pose, camera);
  box_.resize(t.rows(), 4);
  const float inf = std::numeric_limits<float>::infinity();
  for (Eigen::Index f = 0; f < t.rows(); ++f) {
    float x0 = inf, y0 = inf, x1 = -inf, y1 = -inf;
    bool behind = false;
    for (int k = 0; k < 3; ++k) {
      const int v = t(f, k);
      behind = behind || !(cam_(v, 2) > 1e-6);
      x0 = std::min(x0, float(p(v, 0))), x1 = std::max(x1, float(p(v, 0)));
      y0 = std::min(y0, float(p(v, 1))), y1 = std::max(y1, float(p(v, 1)));
    }
    // A triangle reaching behind the camera has no meaningful projected box: always tested.
    if (behind) x0 = y0 = -inf, x1 = y1 = inf;
    box_.row(f) << x0, y0, x1, y1;
  }
}

std::optional<SurfaceHit> SurfacePicker::pick(double x, double y) const {
  if (!std::isfinite(x) || !std::isfinite(y)) return std::nullopt;
  const Eigen::Vector3d dir((x - camera_.cx) / camera_.fx, (y - camera_.cy) / camera_.fy, 1.0);
  const Triangles& t = head_.triangles();
  double best = std::numeric_limits<double>::infinity();
  int bestFace = -1;
  const float fx = float(x), fy = float(y);
  for (Eigen::Index f = 0; f < t.rows(); ++f) {
    if (fx < box_(f, 0) - 0.5f || fx > box_(f, 2) + 0.5f || fy < box_(f, 1) - 0.5f || fy > box_(f, 3) + 0.5f) continue;
    // Möller–Trumbore, both windings (the mesh may be open or inconsistently oriented).
    const Eigen::Vector3d a = cam_.row(t(f, 0)), b = cam_.row(t(f, 1)), c = cam_.row(t(f, 2));
    const Eigen::Vector3d e1 = b - a, e2 = c - a;
    const Eigen::Vector3d pv = dir.cross(e2);
    const double det = e1.dot(pv);
    if (std::abs(det) < 1e-12) continue;
    const double inv = 1.0 / det;
    const Eigen::Vector3d tv = -a;  // ray origin is the camera centre
    const double u = tv.dot(pv) * inv;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d qv = tv.cross(e1);
    const double v = dir.dot(qv) * inv;
    if (v < 0 || u + v > 1) continue;
    const double s = e2.dot(qv) * inv;  // ray parameter = camera z, since dir.z = 1
    if (s > 1e-6 && s < best) best = s, bestFace = int(f);
  }
  if (bestFace < 0) return std::nullopt;
  SurfaceHit h;
  h.triangle = bestFace;
  h.camera = dir * best;
  h.depth = best;
  const Eigen::Vector3d a = cam_.row(t(bestFace, 0)), b = cam_.row(t(bestFace, 1)), c = cam_.row(t(bestFace, 2));
  h.frontFacing = (b - a).cross(c - a).dot(h.camera) < 0;
  h.mesh = head_.frame().toMesh(pose_.inverse().apply(h.camera));
  return h;
}

int nearestVertex(const Positions& v, const Eigen::Vector3d& point) {
  if (v.rows() == 0) return -1;
  Eigen::Index i = 0;
  (v.rowwise() - point.transpose()).rowwise().squaredNorm().minCoeff(&i);
  return int(i);
}

}  // namespace fc
