#include "core/autorig/combine_views.h"

#include <algorithm>
#include <cmath>

namespace fc {
namespace {

// Weiszfeld's iteration for the point with the least summed distance to the observations:
// one wrong view cannot drag it far, unlike the mean.
Eigen::Vector3d geometricMedian(const std::vector<PointObservation>& obs) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const auto& o : obs) m += o.mesh;
  m /= double(obs.size());
  for (int it = 0; it < 50; ++it) {
    Eigen::Vector3d num = Eigen::Vector3d::Zero();
    double den = 0;
    for (const auto& o : obs) {
      const double w = 1.0 / std::max((o.mesh - m).norm(), 1e-9);
      num += w * o.mesh, den += w;
    }
    const Eigen::Vector3d next = num / den;
    if ((next - m).norm() < 1e-9) return next;
    m = next;
  }
  return m;
}

}  // namespace

CombinedPoint combineViews(const std::vector<PointObservation>& obs, double iod, int views,
                           const CombineOptions& opt) {
  CombinedPoint c;
  c.observations = int(obs.size());
  if (obs.empty()) {
    c.reason = "no view found it";
    return c;
  }
  if (!(iod > 0)) {
    c.reason = "no face scale (eye corners not found)";
    return c;
  }
  const Eigen::Vector3d median = geometricMedian(obs);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double wsum = 0, meanConf = 0;
  std::vector<const PointObservation*> in;
  for (const auto& o : obs)
    if ((o.mesh - median).norm() <= opt.inlierIod * iod) in.push_back(&o);
  for (const auto* o : in) {
    const double w = std::max(o->confidence, 1e-3);
    sum += w * o->mesh, wsum += w, meanConf += o->confidence;
  }
  c.inliers = int(in.size());
  if (c.inliers < std::min(opt.minInliers, std::max(views, 1))) {
    c.mesh = median;
    c.reason = c.observations < opt.minInliers ? "seen in too few views" : "the views disagree";
    return c;
  }
  c.mesh = sum / wsum;
  double ss = 0;
  for (const auto* o : in) ss += (o->mesh - c.mesh).squaredNorm();
  c.spreadIod = std::sqrt(ss / double(in.size())) / iod;
  if (c.spreadIod > opt.maxSpreadIod) {
    c.reason = "the views disagree";
    return c;
  }
  meanConf /= double(in.size());
  const double agree = double(c.inliers) / double(std::max(views, c.inliers));
  const double s = c.spreadIod / opt.spreadScaleIod;
  c.confidence = std::clamp(meanConf * agree / (1.0 + s * s), 1e-3, 1.0);
  c.assigned = true;
  return c;
}

}  // namespace fc
