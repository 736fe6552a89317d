#include "core/synth/mouth_cavity.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <optional>
#include <stdexcept>

namespace fc {
namespace {

constexpr int kEyeOuterR = 33, kEyeOuterL = 263;

// Texture coordinates (OBJ convention, v up) of the darkest 15×15-pixel patch of the
// texture, so the cavity samples a dark, even colour.
std::optional<Eigen::Vector2d> darkestTexel(const std::filesystem::path& texture) {
  const cv::Mat img = cv::imread(texture.string(), cv::IMREAD_GRAYSCALE);
  if (img.empty()) return std::nullopt;
  cv::Mat smooth;
  cv::blur(img, smooth, cv::Size(15, 15));
  cv::Point at;
  cv::minMaxLoc(smooth, nullptr, nullptr, &at, nullptr);
  return Eigen::Vector2d((at.x + 0.5) / img.cols, 1 - (at.y + 0.5) / img.rows);
}

}  // namespace

MouthCavity::MouthCavity(const FaceMeshLandmarks& lm, double depthIod) : depthIod_(depthIod) {
  // Lower inner lip from the right inner corner to the left one (+x), then the upper inner
  // lip back: counter-clockwise seen from +Z in the mesh frame (+Y up, subject's left = +X).
  loop_ = lm.group("lipsLowerInner");
  const auto& upper = lm.group("lipsUpperInner");
  loop_.insert(loop_.end(), upper.rbegin(), upper.rend());
}

Positions MouthCavity::appendTo(const Positions& face) const {
  if (face.rows() < kFaceMeshVertexCount) throw std::invalid_argument("MouthCavity: not a 468-vertex face");
  const int n = int(loop_.size());
  Positions out(kFaceMeshVertexCount + vertexCount(), 3);
  out.topRows(kFaceMeshVertexCount) = face.topRows(kFaceMeshVertexCount);
  const double depth = depthIod_ * (face.row(kEyeOuterR) - face.row(kEyeOuterL)).norm();
  Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();
  for (int i : loop_) centre += face.row(i) / double(n);
  for (int k = 0; k < n; ++k) {
    const Eigen::RowVector3d lip = face.row(loop_[size_t(k)]);
    Eigen::RowVector3d back = lip + 0.3 * (centre - lip);  // the cavity narrows inward ...
    back.z() = lip.z() - depth;                             // ... behind each lip point
    out.row(kFaceMeshVertexCount + k) = lip;  // the tube starts exactly at the lip edge
    out.row(kFaceMeshVertexCount + n + k) = back;
  }
  out.row(kFaceMeshVertexCount + 2 * n) = centre - Eigen::RowVector3d(0, 0, 1.3 * depth);
  return out;
}

AvatarMesh MouthCavity::addTo(const AvatarMesh& face) const {
  if (face.vertexCount() != kFaceMeshVertexCount)
    throw std::invalid_argument("MouthCavity: needs a 468-vertex FaceMesh face, got " +
                                std::to_string(face.vertexCount()));
  AvatarMesh out = face;
  const Positions p = appendTo(face.positions());
  std::optional<Eigen::Vector2d> uv;
  if (face.hasTexCoords && !face.texturePath.empty()) uv = darkestTexel(face.texturePath);
  std::vector<TriMesh::VertexHandle> vh;
  for (Eigen::Index i = kFaceMeshVertexCount; i < p.rows(); ++i) {
    vh.push_back(out.mesh.add_vertex(TriMesh::Point(float(p(i, 0)), float(p(i, 1)), float(p(i, 2)))));
    if (uv) out.mesh.set_texcoord2D(vh.back(), TriMesh::TexCoord2D(float(uv->x()), float(uv->y())));
  }
  const int n = int(loop_.size());
  auto lip = [&](int k) { return vh[size_t(k % n)]; };
  auto back = [&](int k) { return vh[size_t(n + k % n)]; };
  // Tube walls facing the tube's axis, back wall facing +Z (out through the mouth).
  for (int k = 0; k < n; ++k) {
    out.mesh.add_face(lip(k), lip(k + 1), back(k));
    out.mesh.add_face(lip(k + 1), back(k + 1), back(k));
    out.mesh.add_face(vh.back(), back(k), back(k + 1));
  }
  out.mesh.update_normals();
  return out;
}

}  // namespace fc
