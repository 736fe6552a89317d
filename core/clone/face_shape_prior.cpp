#include "core/clone/face_shape_prior.h"

#include "core/features/feature_points.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/seed_correspondences.h"

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

namespace fc {

FaceShapePrior loadFaceShapePrior(const std::filesystem::path& meshPath, const std::filesystem::path& landmarksPath) {
  const AvatarMesh mesh = loadAvatarMesh(meshPath);
  FaceShapePrior p;
  p.vertices = mesh.positions();
  p.triangles.resize(mesh.faceCount(), 3);
  int r = 0;
  for (const auto fh : mesh.mesh.faces()) {
    int c = 0;
    for (const auto vh : mesh.mesh.fv_range(fh)) {
      if (c < 3) p.triangles(r, c) = vh.idx();
      ++c;
    }
    ++r;
  }
  p.featureVertex.assign(extendedFeaturePoints().size(), -1);
  for (const auto& c : seedCorrespondences(mesh.vertexCount(), landmarksPath, true))
    p.featureVertex[size_t(c.feature)] = c.vertex;
  return p;
}

FaceShapePrior defaultFaceShapePrior() {
  const auto mesh = builtinAvatarPath();
  return loadFaceShapePrior(mesh, landmarksPathFor(mesh));
}

PlacedPrior placePrior(const FaceShapePrior& prior, const std::vector<cv::Point2f>& pts, const PinholeCamera& cam,
                       double frontDepthMm) {
  // a = F·(X − m̄): the prior in an OpenCV-oriented frame around its centroid.
  const Eigen::RowVector3d mean = prior.vertices.colwise().mean();
  Positions a = prior.vertices.rowwise() - mean;
  a.col(1) *= -1;
  a.col(2) *= -1;
  const double front = a.col(2).minCoeff();  // nose tip: smallest z (nearest the camera)

  std::vector<int> use;
  for (size_t f = 0; f < pts.size() && f < prior.featureVertex.size(); ++f)
    if (prior.featureVertex[f] >= 0 && std::isfinite(pts[f].x) && std::isfinite(pts[f].y)) use.push_back(int(f));
  if (use.size() < 4) throw std::invalid_argument("placePrior: fewer than 4 feature points to fit the face prior");

  // Alternate: with the depths fixed, (u−cx)·Z/fx = s·a_x + C_x is linear in (s, C_x, C_y);
  // then the depth anchor fixes C_z. A few rounds converge (depth varies by ≈ 10 % of Z).
  double s = 1, cz = frontDepthMm - front;
  Eigen::Vector2d cxy(0, 0);
  for (int it = 0; it < 8; ++it) {
    Eigen::MatrixXd A(2 * use.size(), 3);
    Eigen::VectorXd b(2 * use.size());
    for (size_t i = 0; i < use.size(); ++i) {
      const Eigen::RowVector3d ai = a.row(prior.featureVertex[size_t(use[i])]);
      const double z = cz + s * ai.z();
      A.row(2 * i) << ai.x(), 1, 0;
      b(2 * i) = (pts[size_t(use[i])].x - cam.cx) * z / cam.fx;
      A.row(2 * i + 1) << ai.y(), 0, 1;
      b(2 * i + 1) = (pts[size_t(use[i])].y - cam.cy) * z / cam.fy;
    }
    const Eigen::Vector3d x = A.colPivHouseholderQr().solve(b);
    s = x(0);
    cxy = x.tail<2>();
    cz = frontDepthMm - s * front;
  }
  if (!(s > 0)) throw std::invalid_argument("placePrior: the feature points do not fit a face (mirrored?)");

  PlacedPrior out;
  out.scale = s;
  out.cameraVertices = (a * s).rowwise() + Eigen::RowVector3d(cxy.x(), cxy.y(), cz);
  double sq = 0;
  for (int f : use) {
    const Eigen::Vector2d q = cam.project(out.cameraVertices.row(prior.featureVertex[size_t(f)]).transpose());
    sq += (q - Eigen::Vector2d(pts[size_t(f)].x, pts[size_t(f)].y)).squaredNorm();
  }
  out.rmsPx = std::sqrt(sq / double(use.size()));
  return out;
}

}  // namespace fc
