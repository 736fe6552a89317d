#include "core/track/face_relief.h"

#include "core/mesh/builtin_avatars.h"
#include "core/track/initial_cylinder.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fc {
namespace {

// MediaPipe FaceMesh vertices of the points initialCylinder's span is measured from: the
// eye corners (right outer, right inner, left inner, left outer) and the mouth corners.
constexpr int kRightOuter = 33, kRightInner = 133, kLeftInner = 362, kLeftOuter = 263;
constexpr int kMouthRight = 61, kMouthLeft = 291;
constexpr int kFaceMeshVertices = 468;

// The grid: 2° in θ over ±90° (the template's oval reaches 70°), 0.025 in η over ±1.2 (the
// face mesh runs from about −1.1 (forehead) to 0.9 (chin) half heights).
constexpr int kCols = 91, kRows = 97;
constexpr double kThetaMax = M_PI / 2, kEtaMax = 1.2;

double clampUnit(double t) { return std::clamp(t, 0.0, 1.0); }

}  // namespace

double FaceRelief::at(double theta, double eta) const {
  const double gx = clampUnit((theta + thetaMax) / (2 * thetaMax)) * (cols - 1);
  const double gy = clampUnit((eta + etaMax) / (2 * etaMax)) * (rows - 1);
  const int x0 = std::min(int(gx), cols - 2), y0 = std::min(int(gy), rows - 2);
  const double fx = gx - x0, fy = gy - y0;
  const float* r0 = &h[size_t(y0) * size_t(cols)];
  const float* r1 = r0 + cols;
  return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
}

void FaceRelief::gradient(double theta, double eta, double& dTheta, double& dEta) const {
  // One grid step either side: the bilinear surface is piecewise flat within a cell, and the
  // normals only need the face's broad slope (the template's facing test, not shading).
  const double st = 2 * thetaMax / (cols - 1), se = 2 * etaMax / (rows - 1);
  dTheta = (at(theta + st, eta) - at(theta - st, eta)) / (2 * st);
  dEta = (at(theta, eta + se) - at(theta, eta - se)) / (2 * se);
}

MeanFace buildMeanFace(const std::vector<AvatarMesh>& faces) {
  if (faces.empty()) throw std::invalid_argument("buildMeanFace: no faces");
  // The mean face in the head frame (x right, y down, face toward −z), each face scaled to
  // outer eye corners 90 mm apart and centred on its vertices' mean.
  Positions mean = Positions::Zero(kFaceMeshVertices, 3);
  for (const AvatarMesh& f : faces) {
    const Positions p = f.positions();
    if (p.rows() != kFaceMeshVertices) throw std::invalid_argument("buildMeanFace: a face is not a 468-vertex FaceMesh");
    const double scale = 90.0 / (p.row(kRightOuter) - p.row(kLeftOuter)).norm();
    Positions q(p.rows(), 3);
    q.col(0) = scale * p.col(0);
    q.col(1) = -scale * p.col(1);
    q.col(2) = -scale * p.col(2);
    q.rowwise() -= q.colwise().mean();
    mean += q;
  }
  mean /= double(faces.size());

  // The cylinder initialCylinder would fit to this face seen from the front (orthographic:
  // the span proportions are ratios of image distances, the same at any distance).
  const auto xy = [&](int v) { return Eigen::Vector2d(mean(v, 0), mean(v, 1)); };
  const Eigen::Vector2d re = 0.5 * (xy(kRightOuter) + xy(kRightInner)), le = 0.5 * (xy(kLeftInner) + xy(kLeftOuter));
  const Eigen::Vector2d mouth = 0.5 * (xy(kMouthRight) + xy(kMouthLeft)), eyes = 0.5 * (re + le);
  const double eyeDist = (re - le).norm(), eyeMouth = (mouth - eyes).norm();
  const Eigen::Vector2d centre = eyes + kCylinderCentreBelowEyesPerEyeCornerMouth * (mouth - eyes);
  const double radius = 0.5 * kCylinderWidthPerEyeCornerDistance * eyeDist;
  const double halfHeight = 0.5 * kCylinderHeightPerEyeCornerMouth * eyeMouth;

  std::vector<std::array<int, 3>> tris;
  for (const auto fh : faces.front().mesh.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (const auto vh : faces.front().mesh.fv_range(fh))
      if (k < 3) t[size_t(k++)] = vh.idx();
    if (k == 3) tris.push_back(t);
  }
  // The face's surface depth at the span centre (its front-most layer there): the cylinder's
  // front, as fitCylinderToFaceBox puts the cylinder's front on the span centre's ray.
  double front = std::numeric_limits<double>::infinity();
  for (const auto& t : tris) {
    const Eigen::Vector2d a = xy(t[0]), b = xy(t[1]), c = xy(t[2]);
    const double d = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (std::abs(d) < 1e-12) continue;
    const double l1 = ((centre - a).x() * (c - a).y() - (centre - a).y() * (c - a).x()) / d;
    const double l2 = ((b - a).x() * (centre - a).y() - (b - a).y() * (centre - a).x()) / d;
    if (l1 < 0 || l2 < 0 || l1 + l2 > 1) continue;
    front = std::min(front, (1 - l1 - l2) * mean(t[0], 2) + l1 * mean(t[1], 2) + l2 * mean(t[2], 2));
  }
  if (!std::isfinite(front)) throw std::invalid_argument("buildMeanFace: the span centre is not on the face");
  const Eigen::Vector3d axis(centre.x(), centre.y(), front + radius);

  MeanFace out;
  out.faces = int(faces.size());
  out.triangles = tris;
  for (int v = 0; v < kFaceMeshVertices; ++v) {
    const Eigen::Vector3d q = mean.row(v).transpose() - axis;
    out.vertices.emplace_back(q.x() / radius, q.y() / halfHeight, q.z() / radius);
  }
  return out;
}

FaceRelief orientedRelief(std::shared_ptr<const MeanFace> face, const Eigen::Matrix3d& rotation, double k) {
  if (!face || face->vertices.empty()) throw std::invalid_argument("orientedRelief: no face");
  // Each vertex turned about the front point in units of the radius (y scaled by the half
  // height's share k), then in cylinder coordinates; the triangles rasterised into the
  // (θ, η) grid with the radial offset interpolated, keeping the outermost layer (what a ray
  // from the front meets first).
  FaceRelief r;
  r.cols = kCols, r.rows = kRows, r.thetaMax = kThetaMax, r.etaMax = kEtaMax;
  std::vector<double> grid(size_t(kCols) * kRows, std::numeric_limits<double>::quiet_NaN());
  std::vector<Eigen::Vector3d> cyl;  // (grid x, grid y, h)
  const Eigen::Vector3d front(0, 0, -1);
  for (const Eigen::Vector3d& n : face->vertices) {
    const Eigen::Vector3d q = rotation * (Eigen::Vector3d(n.x(), n.y() * k, n.z()) - front) + front;
    const double theta = std::atan2(q.x(), -q.z()), eta = q.y() / k;
    cyl.emplace_back((theta + kThetaMax) / (2 * kThetaMax) * (kCols - 1), (eta + kEtaMax) / (2 * kEtaMax) * (kRows - 1),
                     std::hypot(q.x(), q.z()) - 1);
  }
  for (const auto& t : face->triangles) {
    if (t[0] < 0 || t[1] < 0 || t[2] < 0 || size_t(std::max({t[0], t[1], t[2]})) >= cyl.size()) continue;
    const Eigen::Vector3d &a = cyl[size_t(t[0])], &b = cyl[size_t(t[1])], &c = cyl[size_t(t[2])];
    const double d = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (std::abs(d) < 1e-12) continue;
    const int x0 = std::max(0, int(std::ceil(std::min({a.x(), b.x(), c.x()}))));
    const int x1 = std::min(kCols - 1, int(std::floor(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(0, int(std::ceil(std::min({a.y(), b.y(), c.y()}))));
    const int y1 = std::min(kRows - 1, int(std::floor(std::max({a.y(), b.y(), c.y()}))));
    for (int gy = y0; gy <= y1; ++gy)
      for (int gx = x0; gx <= x1; ++gx) {
        const Eigen::Vector2d pa(gx - a.x(), gy - a.y());
        const double l1 = (pa.x() * (c - a).y() - pa.y() * (c - a).x()) / d;
        const double l2 = ((b - a).x() * pa.y() - (b - a).y() * pa.x()) / d;
        if (l1 < -1e-9 || l2 < -1e-9 || l1 + l2 > 1 + 1e-9) continue;
        const double value = (1 - l1 - l2) * a.z() + l1 * b.z() + l2 * c.z();
        double& cell = grid[size_t(gy) * kCols + size_t(gx)];
        if (!(cell >= value)) cell = value;
      }
  }
  if (std::all_of(grid.begin(), grid.end(), [](double g) { return std::isnan(g); }))
    throw std::invalid_argument("orientedRelief: the face covers no cell of the grid");
  // Beyond the mesh (ears, hair, below the chin) the surface continues as the nearest face
  // edge: grow the covered cells outward one ring at a time.
  for (bool missing = true; missing;) {
    missing = false;
    std::vector<double> next = grid;
    for (int gy = 0; gy < kRows; ++gy)
      for (int gx = 0; gx < kCols; ++gx) {
        if (!std::isnan(grid[size_t(gy) * kCols + size_t(gx)])) continue;
        double sum = 0;
        int n = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int x = gx + dx, y = gy + dy;
            if (x < 0 || y < 0 || x >= kCols || y >= kRows) continue;
            const double g = grid[size_t(y) * kCols + size_t(x)];
            if (!std::isnan(g)) sum += g, ++n;
          }
        if (n) next[size_t(gy) * kCols + size_t(gx)] = sum / n;
        else missing = true;
      }
    grid.swap(next);
  }
  r.h.assign(grid.begin(), grid.end());
  const auto [lo, hi] = std::minmax_element(r.h.begin(), r.h.end());
  r.minOffset = *lo, r.maxOffset = *hi;
  r.face = std::move(face);
  return r;
}

void writeMeanFace(const std::filesystem::path& file, const MeanFace& f) {
  cv::FileStorage fs(file.string(), cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw std::runtime_error("cannot write " + file.string());
  fs << "description"
     << "The mean training face (tests/data/population, split = train) in the frame of the cylinder initialCylinder "
        "fits to its feature points: x, z in units of the cylinder's radius, y in units of its half height, the axis "
        "through the origin, the cylinder's front at (0, 0, -1); MediaPipe FaceMesh vertex order and triangles";
  fs << "faces" << f.faces;
  cv::Mat v(int(f.vertices.size()), 3, CV_64F), t(int(f.triangles.size()), 3, CV_32S);
  for (int i = 0; i < v.rows; ++i)
    for (int c = 0; c < 3; ++c) v.at<double>(i, c) = f.vertices[size_t(i)][c];
  for (int i = 0; i < t.rows; ++i)
    for (int c = 0; c < 3; ++c) t.at<int>(i, c) = f.triangles[size_t(i)][size_t(c)];
  fs << "vertices" << v << "triangles" << t;
}

MeanFace readMeanFace(const std::filesystem::path& file) {
  cv::FileStorage fs;
  if (!std::filesystem::is_regular_file(file) || !fs.open(file.string(), cv::FileStorage::READ))
    throw std::runtime_error("cannot read the mean face " + file.string());
  MeanFace f;
  cv::Mat v, t;
  fs["faces"] >> f.faces;
  fs["vertices"] >> v;
  fs["triangles"] >> t;
  if (v.type() != CV_64F || v.cols != 3 || v.rows < 3 || t.type() != CV_32S || t.cols != 3 || t.rows < 1)
    throw std::runtime_error(file.string() + ": needs an N×3 double 'vertices' and an M×3 int 'triangles' matrix");
  for (int i = 0; i < v.rows; ++i) {
    const Eigen::Vector3d p(v.at<double>(i, 0), v.at<double>(i, 1), v.at<double>(i, 2));
    if (!p.allFinite() || p.norm() > 10) throw std::runtime_error(file.string() + ": vertex " + std::to_string(i) + " is not finite or far outside the cylinder");
    f.vertices.push_back(p);
  }
  for (int i = 0; i < t.rows; ++i) {
    std::array<int, 3> tri{t.at<int>(i, 0), t.at<int>(i, 1), t.at<int>(i, 2)};
    for (int c : tri)
      if (c < 0 || c >= v.rows) throw std::runtime_error(file.string() + ": triangle " + std::to_string(i) + " names a vertex out of range");
    f.triangles.push_back(tri);
  }
  return f;
}

std::shared_ptr<const FaceRelief> defaultFaceRelief() {
  static const std::shared_ptr<const FaceRelief> relief = []() -> std::shared_ptr<const FaceRelief> {
    try {
      auto face = std::make_shared<const MeanFace>(readMeanFace(resourceDir() / "track" / "face_relief.yml"));
      return std::make_shared<const FaceRelief>(orientedRelief(face));
    } catch (const std::exception&) {
      return nullptr;
    }
  }();
  return relief;
}

}  // namespace fc
