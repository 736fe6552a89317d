#include "core/synth/synthetic_head.h"

#include <opencv2/imgproc.hpp>

#include <stdexcept>
#include <vector>

namespace fc {

Eigen::Vector3d HeadFrame::toHead(const Eigen::Vector3d& m) const {
  const Eigen::Vector3d d = m - meshCentre;
  return mmPerUnit * Eigen::Vector3d(d.x(), -d.y(), -d.z());
}

Positions HeadFrame::toHeadPositions(const Positions& m) const {
  Positions h(m.rows(), 3);
  for (Eigen::Index i = 0; i < m.rows(); ++i) h.row(i) = toHead(Eigen::Vector3d(m.row(i).transpose())).transpose();
  return h;
}

Eigen::Vector3d HeadFrame::toMesh(const Eigen::Vector3d& h) const {
  // diag(1,-1,-1) is its own inverse.
  return Eigen::Vector3d(h.x(), -h.y(), -h.z()) / mmPerUnit + meshCentre;
}

SyntheticHead::SyntheticHead(const AvatarMesh& avatar, double headWidthMm) {
  rest_ = avatar.positions();
  if (rest_.rows() == 0) throw std::invalid_argument("SyntheticHead: mesh has no vertices");
  triangles_.resize(avatar.faceCount(), 3);
  int f = 0;
  for (const auto fh : avatar.mesh.faces()) {
    int k = 0;
    for (const auto vh : avatar.mesh.fv_range(fh)) {
      if (k < 3) triangles_(f, k) = vh.idx();
      ++k;
    }
    if (k != 3) throw std::invalid_argument("SyntheticHead: mesh is not a triangle mesh");
    ++f;
  }
  const Eigen::Vector3d lo = rest_.colwise().minCoeff().transpose();
  const Eigen::Vector3d hi = rest_.colwise().maxCoeff().transpose();
  frame_.meshCentre = 0.5 * (lo + hi);
  const Eigen::Vector3d size = hi - lo;
  if (headWidthMm > 0) {
    frame_.mmPerUnit = headWidthMm / size.x();
  } else {
    // A mesh whose widest extent is under 50 units cannot be a head in millimetres: it is
    // unit-sized (Suzanne), so give it a real head's width.
    frame_.mmPerUnit = size.maxCoeff() > 50.0 ? 1.0 : kDefaultHeadWidthMm / size.x();
  }
  extentMm_ = frame_.mmPerUnit * size;
}

Positions SyntheticHead::headVertices(const Positions* deformed) const {
  if (deformed && deformed->rows() != rest_.rows())
    throw std::invalid_argument("SyntheticHead: deformed vertices have the wrong row count");
  return frame_.toHeadPositions(deformed ? *deformed : rest_);
}

Positions SyntheticHead::cameraVertices(const Positions* deformed, const HeadPose& pose) const {
  const Positions h = headVertices(deformed);
  const Eigen::Matrix3d r = pose.R();
  Positions c = h * r.transpose();
  c.rowwise() += pose.translation.transpose();
  return c;
}

ImagePoints SyntheticHead::projectVertices(const Positions* deformed, const HeadPose& pose,
                                           const PinholeCamera& camera) const {
  const Positions c = cameraVertices(deformed, pose);
  ImagePoints uv(c.rows(), 2);
  for (Eigen::Index i = 0; i < c.rows(); ++i) uv.row(i) = camera.project(c.row(i).transpose()).transpose();
  return uv;
}

cv::Mat SyntheticHead::silhouette(const Positions* deformed, const HeadPose& pose, const PinholeCamera& camera) const {
  const ImagePoints uv = projectVertices(deformed, pose, camera);
  cv::Mat mask(camera.height, camera.width, CV_8U, cv::Scalar(0));
  // Sub-pixel vertices (4 fractional bits) so the mask's edges agree with the GPU's raster.
  constexpr int kShift = 4;
  constexpr double kScale = 1 << kShift;
  std::vector<cv::Point> tri(3);
  for (Eigen::Index f = 0; f < triangles_.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = triangles_(f, k);
      tri[k] = cv::Point(cvRound(uv(v, 0) * kScale), cvRound(uv(v, 1) * kScale));
    }
    cv::fillConvexPoly(mask, tri, cv::Scalar(255), cv::LINE_8, kShift);
  }
  return mask;
}

double SyntheticHead::defaultDistanceMm(const PinholeCamera& camera, double heightFraction) const {
  return camera.fy * extentMm_.y() / (heightFraction * camera.height);
}

HeadPose SyntheticHead::frontalPose(const PinholeCamera& camera) const {
  HeadPose p;
  p.translation = Eigen::Vector3d(0, 0, defaultDistanceMm(camera));
  return p;
}

}  // namespace fc
