#include "core/synth/raster_synthetic_renderer.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fc {
namespace {

constexpr float kFar = std::numeric_limits<float>::infinity();

cv::Vec3f sampleBilinear(const cv::Mat& tex, double x, double y) {
  x = std::clamp(x, 0.0, double(tex.cols - 1));
  y = std::clamp(y, 0.0, double(tex.rows - 1));
  const int x0 = int(x), y0 = int(y);
  const int x1 = std::min(x0 + 1, tex.cols - 1), y1 = std::min(y0 + 1, tex.rows - 1);
  const float ax = float(x - x0), ay = float(y - y0);
  const cv::Vec3f* r0 = tex.ptr<cv::Vec3f>(y0);
  const cv::Vec3f* r1 = tex.ptr<cv::Vec3f>(y1);
  return (r0[x0] * (1 - ax) + r0[x1] * ax) * (1 - ay) + (r1[x0] * (1 - ax) + r1[x1] * ax) * ay;
}

// Area-weighted vertex normals of the posed surface (camera frame), outward by the winding.
std::vector<Eigen::Vector3d> vertexNormals(const Positions& cam, const Triangles& tris) {
  std::vector<Eigen::Vector3d> n(size_t(cam.rows()), Eigen::Vector3d::Zero());
  for (Eigen::Index f = 0; f < tris.rows(); ++f) {
    const Eigen::Vector3d a = cam.row(tris(f, 0)), b = cam.row(tris(f, 1)), c = cam.row(tris(f, 2));
    const Eigen::Vector3d fn = (b - a).cross(c - a);  // length = twice the area
    for (int k = 0; k < 3; ++k) n[size_t(tris(f, k))] += fn;
  }
  for (auto& v : n) {
    const double len = v.norm();
    v = len > 0 ? Eigen::Vector3d(v / len) : Eigen::Vector3d(0, 0, -1);
  }
  return n;
}

}  // namespace

RasterSyntheticRenderer::RasterSyntheticRenderer(const AvatarMesh& avatar, double headWidthMm, RasterOptions options)
    : head_(avatar, headWidthMm), opt_(options) {
  opt_.supersample = std::clamp(opt_.supersample, 1, 4);
  if (avatar.hasTexCoords && !avatar.texturePath.empty()) {
    const cv::Mat img = cv::imread(avatar.texturePath.string(), cv::IMREAD_COLOR);
    if (img.empty()) throw std::runtime_error("RasterSyntheticRenderer: cannot read texture " + avatar.texturePath.string());
    img.convertTo(texture_, CV_32FC3, 1.0 / 255.0);
    uv_.reserve(size_t(avatar.vertexCount()));
    for (const auto vh : avatar.mesh.vertices()) {
      const auto t = avatar.mesh.texcoord2D(vh);
      // OBJ's v = 0 is the image's bottom row; texel centres at integer pixel coordinates.
      uv_.emplace_back(t[0] * texture_.cols - 0.5, (1.0 - t[1]) * texture_.rows - 0.5);
    }
  }
}

void RasterSyntheticRenderer::rasterise(const Positions* deformed, const HeadPose& pose, const SceneOptions& scene,
                                        cv::Mat& depth, cv::Mat* colour, cv::Mat* coverage) const {
  const PinholeCamera& pc = scene.camera;
  const int s = colour ? opt_.supersample : 1;
  if (colour && !coverage) throw std::invalid_argument("RasterSyntheticRenderer: colour needs coverage");
  // The supersampled camera: sub-pixel j of pixel x is centred at x − ½ + (j + ½)/s.
  const double fx = pc.fx * s, fy = pc.fy * s, cx = pc.cx * s + 0.5 * (s - 1), cy = pc.cy * s + 0.5 * (s - 1);
  const Positions cam = head_.cameraVertices(deformed, pose);
  const Triangles& tris = head_.triangles();
  const Eigen::Index n = cam.rows();
  // Only the face's bounding rectangle (whole pixels) is rasterised: buffers, resampling and
  // compositing then cost what the face covers, not the frame (1280×720 at 2×2 would be 59 MB).
  double lx = pc.width, ly = pc.height, hx = -1, hy = -1;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (cam(i, 2) <= 1e-6) continue;
    const Eigen::Vector2d q = pc.project(cam.row(i).transpose());
    lx = std::min(lx, q.x()), ly = std::min(ly, q.y()), hx = std::max(hx, q.x()), hy = std::max(hy, q.y());
  }
  // Clamped before the integer conversion: a vertex just in front of the camera projects
  // arbitrarily far.
  lx = std::clamp(lx, -1.0, double(pc.width)), hx = std::clamp(hx, -1.0, double(pc.width));
  ly = std::clamp(ly, -1.0, double(pc.height)), hy = std::clamp(hy, -1.0, double(pc.height));
  const cv::Rect roi = cv::Rect(cv::Point(int(std::floor(lx)) - 1, int(std::floor(ly)) - 1),
                                cv::Point(int(std::ceil(hx)) + 2, int(std::ceil(hy)) + 2)) &
                       cv::Rect(0, 0, pc.width, pc.height);
  depth = cv::Mat(pc.height, pc.width, CV_32F, cv::Scalar(kFar));
  if (colour) {
    *colour = cv::Mat(pc.height, pc.width, CV_32FC3, cv::Scalar::all(0));
    *coverage = cv::Mat(pc.height, pc.width, CV_32F, cv::Scalar(0));
  }
  if (roi.empty()) return;
  const int W = roi.width * s, H = roi.height * s;
  const double ox = roi.x * s, oy = roi.y * s;  // the ROI's origin in supersampled pixels
  std::vector<Eigen::Vector3d> scr(static_cast<size_t>(n));  // x, y (supersampled ROI pixels), 1/z
  for (Eigen::Index i = 0; i < n; ++i) {
    const double z = cam(i, 2);
    scr[size_t(i)] = z > 1e-6 ? Eigen::Vector3d(fx * cam(i, 0) / z + cx - ox, fy * cam(i, 1) / z + cy - oy, 1.0 / z)
                              : Eigen::Vector3d(0, 0, -1);  // behind the camera: never drawn
  }
  const std::vector<Eigen::Vector3d> normals = colour ? vertexNormals(cam, tris) : std::vector<Eigen::Vector3d>{};
  const double az = scene.lightAzimuthDeg * M_PI / 180.0, el = scene.lightElevationDeg * M_PI / 180.0;
  const Eigen::Vector3d toLight(std::sin(az) * std::cos(el), -std::sin(el), -std::cos(az) * std::cos(el));
  const cv::Vec3f flat(scene.untexturedColour[0] / 255.f, scene.untexturedColour[1] / 255.f,
                       scene.untexturedColour[2] / 255.f);

  cv::Mat zbuf(H, W, CV_32F, cv::Scalar(kFar));
  cv::Mat col;
  if (colour) col = cv::Mat(H, W, CV_32FC3, cv::Scalar::all(0));
  for (Eigen::Index f = 0; f < tris.rows(); ++f) {
    const int ia = tris(f, 0), ib = tris(f, 1), ic = tris(f, 2);
    const Eigen::Vector3d &A = scr[size_t(ia)], &B = scr[size_t(ib)], &C = scr[size_t(ic)];
    if (A.z() <= 0 || B.z() <= 0 || C.z() <= 0) continue;
    const double area = (B.x() - A.x()) * (C.y() - A.y()) - (B.y() - A.y()) * (C.x() - A.x());
    if (std::abs(area) < 1e-12) continue;
    const auto lo = [](double v, int n) { return int(std::ceil(std::clamp(v, -1.0, double(n)))); };
    const auto hi = [](double v, int n) { return int(std::floor(std::clamp(v, -1.0, double(n)))); };
    const int x0 = std::max(0, lo(std::min({A.x(), B.x(), C.x()}), W));
    const int x1 = std::min(W - 1, hi(std::max({A.x(), B.x(), C.x()}), W));
    const int y0 = std::max(0, lo(std::min({A.y(), B.y(), C.y()}), H));
    const int y1 = std::min(H - 1, hi(std::max({A.y(), B.y(), C.y()}), H));
    for (int y = y0; y <= y1; ++y) {
      float* zr = zbuf.ptr<float>(y);
      cv::Vec3f* cr = colour ? col.ptr<cv::Vec3f>(y) : nullptr;
      for (int x = x0; x <= x1; ++x) {
        // Screen-space barycentrics (either winding: both faces of the surface are drawn).
        const double la = ((B.x() - x) * (C.y() - y) - (B.y() - y) * (C.x() - x)) / area;
        const double lb = ((C.x() - x) * (A.y() - y) - (C.y() - y) * (A.x() - x)) / area;
        const double lc = 1.0 - la - lb;
        if (la < 0 || lb < 0 || lc < 0) continue;
        const double invZ = la * A.z() + lb * B.z() + lc * C.z();
        const float z = float(1.0 / invZ);
        if (z >= zr[x]) continue;
        zr[x] = z;
        if (!cr) continue;
        // Perspective-correct weights for everything carried on the surface.
        const double wa = la * A.z() / invZ, wb = lb * B.z() / invZ, wc = lc * C.z() / invZ;
        Eigen::Vector3d nrm = wa * normals[size_t(ia)] + wb * normals[size_t(ib)] + wc * normals[size_t(ic)];
        const Eigen::Vector3d p = wa * cam.row(ia) + wb * cam.row(ib) + wc * cam.row(ic);
        if (nrm.dot(p) > 0) nrm = -nrm;  // the back of the surface (inside the mouth): two-sided light
        const double len = nrm.norm();
        const double ndl = len > 0 ? nrm.dot(toLight) / len : 0.0;
        const double diffuse = std::max(0.0, (ndl + opt_.wrap) / (1.0 + opt_.wrap));
        const float shade = float(scene.ambient + (1.0 - scene.ambient) * std::max(0.0, scene.lightGain) * diffuse);
        cv::Vec3f albedo = flat;
        if (!texture_.empty()) {
          const Eigen::Vector2d t = wa * uv_[size_t(ia)] + wb * uv_[size_t(ib)] + wc * uv_[size_t(ic)];
          albedo = sampleBilinear(texture_, t.x(), t.y());
        }
        cr[x] = albedo * shade;
      }
    }
  }
  if (!colour) {
    zbuf.copyTo(depth(roi));
    return;
  }
  cv::Mat covered;
  cv::compare(zbuf, kFar, covered, cv::CMP_LT);  // 255 where the face was drawn
  covered.convertTo(covered, CV_32F, 1.0 / 255.0);
  // Colour is premultiplied by coverage (0 off the face), so the box average composes exactly.
  cv::Mat c, a, z;
  cv::resize(col, c, roi.size(), 0, 0, cv::INTER_AREA);
  cv::resize(covered, a, roi.size(), 0, 0, cv::INTER_AREA);
  cv::resize(zbuf, z, roi.size(), 0, 0, cv::INTER_NEAREST);  // one sample of each block
  c.copyTo((*colour)(roi));
  a.copyTo((*coverage)(roi));
  z.copyTo(depth(roi));
}

cv::Mat RasterSyntheticRenderer::render(const Positions* deformed, const HeadPose& pose, const SceneOptions& scene) {
  const PinholeCamera& pc = scene.camera;
  if (!scene.background.empty() &&
      (scene.background.cols != pc.width || scene.background.rows != pc.height || scene.background.type() != CV_8UC3))
    throw std::invalid_argument("RasterSyntheticRenderer: background must be a camera-sized BGR image");
  cv::Mat depth, colour, coverage;
  rasterise(deformed, pose, scene, depth, &colour, &coverage);
  cv::Mat bg = scene.background.empty() ? cv::Mat(pc.height, pc.width, CV_8UC3, cv::Scalar(128, 128, 128))
                                        : scene.background;
  cv::Mat out(pc.height, pc.width, CV_8UC3);
  for (int y = 0; y < pc.height; ++y) {
    const cv::Vec3b* b = bg.ptr<cv::Vec3b>(y);
    const cv::Vec3f* c = colour.ptr<cv::Vec3f>(y);
    const float* a = coverage.ptr<float>(y);
    cv::Vec3b* o = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < pc.width; ++x)
      for (int k = 0; k < 3; ++k)
        o[x][k] = cv::saturate_cast<uchar>(b[x][k] * (1.0f - a[x]) + 255.0f * c[x][k]);
  }
  return out;
}

std::vector<bool> RasterSyntheticRenderer::visibleVertices(const Positions* deformed, const HeadPose& pose,
                                                           const SceneOptions& scene) {
  cv::Mat depth;
  rasterise(deformed, pose, scene, depth, nullptr, nullptr);
  const int w = scene.camera.width, h = scene.camera.height;
  const Positions cam = head_.cameraVertices(deformed, pose);
  const ImagePoints uv = head_.projectVertices(deformed, pose, scene.camera);
  std::vector<bool> visible(size_t(cam.rows()), false);
  for (Eigen::Index i = 0; i < cam.rows(); ++i) {
    const int x = cvRound(uv(i, 0)), y = cvRound(uv(i, 1));
    if (x < 0 || y < 0 || x >= w || y >= h || cam(i, 2) <= 0) continue;
    float zFar = 0;  // the farthest surface in the 3×3 neighbourhood (background = +inf)
    for (int yy = std::max(0, y - 1); yy <= std::min(h - 1, y + 1); ++yy)
      for (int xx = std::max(0, x - 1); xx <= std::min(w - 1, x + 1); ++xx) zFar = std::max(zFar, depth.at<float>(yy, xx));
    visible[size_t(i)] = cam(i, 2) <= double(zFar) + kVisibilityToleranceMm;
  }
  return visible;
}

}  // namespace fc
