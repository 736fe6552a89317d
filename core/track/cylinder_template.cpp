#include "core/track/cylinder_template.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace fc {
namespace {
// (θ/θmax)² + (y/ymax)² of a pixel's bare-cylinder hit beyond which its relief hit is
// outside the oval: 1.3² (the relief's hit is deeper than the cylinder's over most of the
// face, which moves θ outward, by less than 30 % of the oval's reach).
constexpr double kBareOvalMargin = 1.69;
}  // namespace

cv::Rect projectedFaceRect(const CylinderModel& cyl, const HeadPose& pose, const PinholeCamera& cam,
                           int margin) {
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  bool any = false;
  for (int i = 0; i <= 12; ++i) {
    const double theta = (-90 + 15.0 * i) * M_PI / 180;
    for (double y : {-cyl.halfHeight, 0.0, cyl.halfHeight}) {
      const Eigen::Vector3d X = pose.apply(cyl.surfacePoint(theta, y));
      if (X.z() <= 1) continue;
      const Eigen::Vector2d u = cam.project(X);
      x0 = std::min(x0, u.x()), y0 = std::min(y0, u.y());
      x1 = std::max(x1, u.x()), y1 = std::max(y1, u.y());
      any = true;
    }
  }
  if (!any) return {};
  const cv::Rect r(int(std::floor(x0)) - margin, int(std::floor(y0)) - margin, int(x1 - x0) + 2 * margin + 2,
                   int(y1 - y0) + 2 * margin + 2);
  return r & cv::Rect(0, 0, cam.width, cam.height);
}

CylinderTemplate sampleCylinderTemplate(const TrackingPyramid& pyr, const CylinderModel& cyl,
                                        const HeadPose& pose, const TemplateOptions& opt,
                                        const cv::Mat& exclude) {
  CylinderTemplate tpl;
  tpl.pose = pose;
  tpl.levels.resize(pyr.levels.size());
  const double thetaMax = opt.thetaMaxDeg * M_PI / 180;
  const CylinderModel::HeadFrameCamera hc = CylinderModel::headFrameCamera(pose);
  std::optional<CylinderModel> bare;
  if (cyl.relief) {
    bare = cyl;
    bare->relief.reset();
    bare->verticalSemiAxis = 0;
  }
  for (size_t l = 0; l < pyr.levels.size(); ++l) {
    const PyramidLevel& lv = pyr.levels[l];
    // Inside the frame's level by a pixel (as ever) and inside what the pyramid holds of it.
    const cv::Rect held = lv.region() & cv::Rect(1, 1, lv.camera.width - 2, lv.camera.height - 2);
    const cv::Rect box = projectedFaceRect(cyl, pose, lv.camera, 0) & held;
    if (box.area() <= 0) continue;
    // The face oval covers about π/4 of its box; pick the stride that keeps the count bounded.
    const double expected = 0.8 * box.area();
    const int stride = std::max(1, int(std::ceil(std::sqrt(expected / opt.maxPointsPerLevel))));
    TemplateLevel& tl = tpl.levels[l];
    tl.points.reserve(size_t(opt.maxPointsPerLevel));
    tl.normals.reserve(size_t(opt.maxPointsPerLevel));
    tl.intensity.reserve(size_t(opt.maxPointsPerLevel));
    for (int v = box.y; v < box.y + box.height; v += stride) {
      const float* row = lv.gray.ptr<float>(v - lv.origin.y);
      double hint = std::numeric_limits<double>::quiet_NaN();  // the last hit along the row (relief)
      for (int u = box.x; u < box.x + box.width; u += stride) {
        if (bare) {
          // The relief's hits are costlier than the quadric's: pixels whose bare-cylinder
          // hit is well outside the oval are skipped first (the relief moves a hit's θ by
          // less than this margin inside the oval's reach).
          const auto c = bare->rayHit(hc, lv.camera, u, v);
          if (!c) continue;
          const double a = std::atan2(c->x(), -c->z()) / thetaMax, b = c->y() / (opt.heightFraction * cyl.halfHeight);
          if (a * a + b * b > kBareOvalMargin) continue;
        }
        const auto hit = cyl.rayHit(hc, lv.camera, u, v, &hint);
        if (!hit) continue;
        const double theta = std::atan2(hit->x(), -hit->z());
        const double a = theta / thetaMax, b = hit->y() / (opt.heightFraction * cyl.halfHeight);
        if (a * a + b * b > 1) continue;
        if (cyl.facing(hc, *hit) < opt.minFacing) continue;
        if (!exclude.empty()) {
          const int x0 = std::min(exclude.cols - 1, u << l), y0 = std::min(exclude.rows - 1, v << l);
          if (exclude.at<uchar>(y0, x0)) continue;
        }
        tl.points.push_back(*hit);
        tl.normals.push_back(cyl.normalAt(*hit));
        tl.intensity.push_back(row[u - lv.origin.x]);
      }
    }
  }
  return tpl;
}

}  // namespace fc
