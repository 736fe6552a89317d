#include "core/track/template_registration.h"

#include "core/track/motion_jacobian.h"
#include "core/track/robust_weights.h"
#include "core/track/shading_field.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace fc {
namespace {

// Points of one template level that are visible in the frame at the current pose, with
// what one Gauss–Newton iteration needs from each.
struct Samples {
  std::vector<Eigen::Vector3d> X;  // camera frame
  std::vector<float> I, gx, gy, T, facing;
  std::vector<Eigen::Vector3f> normal;  // camera frame (for the shading field)
  std::vector<cv::Point2f> pixel;  // in the level's pixels
  std::vector<int> index;          // template point index
  size_t size() const { return X.size(); }
  // Room for every template point; collect() writes by index and trims once at the end
  // (push_back on eight arrays per point showed in the pipeline's profile).
  void reserveAll(size_t n) {
    X.resize(n), I.resize(n), gx.resize(n), gy.resize(n), T.resize(n), facing.resize(n), normal.resize(n), pixel.resize(n),
        index.resize(n);
  }
  void trim(size_t n) { reserveAll(n); }
};

// Bilinear weights shared by the three images sampled at one point: the grey level and its
// gradient images are windows of the level offset by whole pixels, so the fractional parts
// are the same. at(img, dx, dy): img's pixel (0, 0) is the level's (dx, dy).
struct BilinearTap {
  int x0, y0;
  float ax, ay;
  float at(const cv::Mat& img, int dx, int dy) const {
    const float* r0 = img.ptr<float>(y0 - dy) + (x0 - dx);
    const float* r1 = img.ptr<float>(y0 - dy + 1) + (x0 - dx);
    return (1 - ay) * ((1 - ax) * r0[0] + ax * r0[1]) + ay * ((1 - ax) * r1[0] + ax * r1[1]);
  }
};

void collect(const TemplateLevel& tl, const PyramidLevel& lv, const HeadPose& pose, double minFacing,
             Samples& s) {
  const Eigen::Matrix3d R = pose.R();
  const Eigen::Vector3d& t = pose.translation;
  const PinholeCamera& c = lv.camera;
  const cv::Rect& g = lv.gradRoi;
  const float umin = std::max(0, g.x), vmin = std::max(0, g.y);
  const float umax = g.x + g.width - 1.001f, vmax = g.y + g.height - 1.001f;
  s.reserveAll(tl.points.size());
  size_t n = 0;
  for (size_t i = 0; i < tl.points.size(); ++i) {
    const Eigen::Vector3d& p = tl.points[i];
    const Eigen::Vector3d X = R * p + t;
    if (X.z() <= 1) continue;
    // The surface normal turned into the camera frame; the point faces the camera when the
    // normal points back along the viewing ray.
    const Eigen::Vector3d nc = R * tl.normals[i];
    const double facing = -nc.dot(X) / X.norm();
    if (facing < minFacing) continue;
    const float u = float(c.fx * X.x() / X.z() + c.cx), v = float(c.fy * X.y() / X.z() + c.cy);
    if (!(u >= umin && v >= vmin && u < umax && v < vmax)) continue;
    const BilinearTap tap{int(u), int(v), u - int(u), v - int(v)};
    s.X[n] = X;
    s.I[n] = tap.at(lv.gray, lv.origin.x, lv.origin.y);
    s.gx[n] = tap.at(lv.gx, g.x, g.y);
    s.gy[n] = tap.at(lv.gy, g.x, g.y);
    s.T[n] = tl.intensity[i];
    s.facing[n] = float(facing);
    s.normal[n] = nc.cast<float>();
    s.pixel[n] = cv::Point2f(u, v);
    s.index[n] = int(i);
    ++n;
  }
  s.trim(n);
}

// Residuals I − T after matching the frame samples' mean and spread to the template's
// (closed-form gain/offset compensation of a global lighting change, held fixed within a
// Gauss–Newton step). The statistics are weighted by the previous iteration's robust
// weights, so an occluder does not shift them. With a shading field (shading_field.h) the
// frame's samples are first divided by the fitted field, so a light that moved across the
// face is compensated point by point. scale[k]: the factor on point k's image gradient in
// the Jacobian (the gain over the field there).
void normalisedResiduals(const Samples& s, const std::vector<float>& pointWeight, const ShadingFieldOptions& shading,
                         std::vector<float>& r, std::vector<float>& scale) {
  const size_t n = s.X.size();
  std::vector<float> w(n, 1.0f);
  if (!pointWeight.empty())
    for (size_t k = 0; k < n; ++k) w[k] = pointWeight[s.index[k]];
  double sw = 0;
  for (size_t k = 0; k < n; ++k) sw += w[k];
  if (sw < 1e-9) std::fill(w.begin(), w.end(), 1.0f), sw = double(n);
  const std::vector<float> field = fitShadingField(s.I, s.T, s.normal, w, shading);
  double mi = 0, mt = 0, vi = 0, vt = 0;
  for (size_t k = 0; k < n; ++k) mi += w[k] * s.I[k] / field[k], mt += w[k] * s.T[k];
  mi /= sw, mt /= sw;
  for (size_t k = 0; k < n; ++k) {
    const double i = s.I[k] / field[k] - mi, t = s.T[k] - mt;
    vi += w[k] * i * i, vt += w[k] * t * t;
  }
  const double gain = vi > 1e-6 ? std::sqrt(vt / vi) : 1.0;
  r.resize(n);
  scale.resize(n);
  for (size_t k = 0; k < n; ++k) {
    r[k] = float(gain * (s.I[k] / field[k] - mi) + mt - s.T[k]);
    scale[k] = float(gain / field[k]);
  }
}

// The robust scale: MAD, capped (see RegistrationOptions::sigmaCeiling).
double cappedScale(const std::vector<float>& r, const RegistrationOptions& opt) {
  const double mad = robustScale(r, opt.sigmaFloor);
  if (mad <= opt.sigmaCeiling) return mad;
  const double cut = opt.tukeyC * opt.sigmaCeiling;
  size_t kept = 0;
  for (float x : r) kept += std::abs(x) < cut;
  return kept >= opt.minInlierShare * r.size() ? opt.sigmaCeiling : mad;
}

}  // namespace

RegistrationResult registerTemplate(const CylinderTemplate& tpl, const TrackingPyramid& frame,
                                    const HeadPose& start, const RegistrationOptions& opt) {
  RegistrationResult res;
  res.pose = start;
  const int nLevels = int(std::min(tpl.levels.size(), frame.levels.size()));
  if (nLevels == 0) return res;
  const int top = std::min(opt.coarsestLevel, nLevels - 1);
  const int bottom = std::clamp(opt.finestLevel, 0, top);
  Samples s;
  std::vector<float> r, scale;
  std::vector<float> pointWeight;  // last robust weight of each template point (this level)
  for (int l = top; l >= bottom; --l) {
    const TemplateLevel& tl = tpl.levels[l];
    const PyramidLevel& lv = frame.levels[l];
    if (tl.points.size() < 20) continue;
    pointWeight.assign(tl.points.size(), 1.0f);
    for (int it = 0; it < opt.maxIterations; ++it) {
      collect(tl, lv, res.pose, opt.minFacing, s);
      const size_t n = s.X.size();
      if (n < 20) break;
      // The field's own robust refits matter only while the registration's weights are still
      // all 1 (the first iteration of a level); later iterations pass the IRLS weights, which
      // already leave the mouth's cavity or a hand out. They doubled the pose stage's time.
      ShadingFieldOptions shading = opt.shading;
      if (it > 0) shading.robustPasses = 0;
      normalisedResiduals(s, pointWeight, shading, r, scale);
      const double sigma = cappedScale(r, opt);
      const double c = opt.tukeyC * sigma;
      // Normal equations of eq. (2) with IRLS weights; the facing cosine also down-weights
      // points seen obliquely, whose pixels are stretched and least reliable.
      Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
      Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
      for (size_t k = 0; k < n; ++k) {
        const double robust = tukeyWeight(r[k], c);
        pointWeight[s.index[k]] = float(robust);
        const double wk = robust * s.facing[k];
        if (wk <= 0) continue;
        const ProjectionJacobian Ju = projectionJacobian(s.X[k], lv.camera.fx, lv.camera.fy);
        const Eigen::Matrix<double, 1, 6> J = double(scale[k]) * (s.gx[k] * Ju.row(0) + s.gy[k] * Ju.row(1));
        // Lower triangle by hand: Eigen's general rank update is slower for one 6-vector.
        for (int a = 0; a < 6; ++a) {
          const double wa = wk * J[a];
          for (int c2 = 0; c2 <= a; ++c2) H(a, c2) += wa * J[c2];
          b[a] += wa * r[k];
        }
      }
      H = H.selfadjointView<Eigen::Lower>();
      // A whisper of Levenberg damping keeps textureless templates from producing wild steps.
      H.diagonal() *= 1.0 + 1e-6;
      H.diagonal().array() += 1e-9;
      const MotionParams mu = -H.ldlt().solve(b);
      if (!mu.allFinite()) break;
      res.pose = motionToPose(mu) * res.pose;
      ++res.iterations;
      if (mu.head<3>().norm() < opt.stepTolRad && mu.tail<3>().norm() < opt.stepTolMm) break;
    }
  }
  // Quality at the final pose on the finest level used.
  collect(tpl.levels[bottom], frame.levels[bottom], res.pose, opt.minFacing, s);
  const size_t n = s.X.size();
  res.visibleFraction = tpl.levels[bottom].points.empty() ? 0 : double(n) / tpl.levels[bottom].points.size();
  if (n >= 20) {
    const bool weighted = pointWeight.size() == tpl.levels[bottom].points.size();
    ShadingFieldOptions shading = opt.shading;
    if (weighted) shading.robustPasses = 0;  // as in the iterations: the IRLS weights are there
    normalisedResiduals(s, weighted ? pointWeight : std::vector<float>{}, shading, r, scale);
    size_t good = 0;
    for (size_t k = 0; k < n; ++k) good += std::abs(r[k]) < opt.inlierResidual;
    res.quality = double(good) / n;
    res.robustSigma = robustScale(r, 0);
    const double cut = std::max(opt.inlierResidual, opt.tukeyC * cappedScale(r, opt));
    const float toLevel0 = float(1 << bottom);
    for (size_t k = 0; k < n; ++k)
      if (std::abs(r[k]) >= cut) res.outlierPixels.push_back(s.pixel[k] * toLevel0);
  }
  return res;
}

}  // namespace fc
