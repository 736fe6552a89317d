#pragma once
// The second implementation of fc::SyntheticRenderer: a small z-buffered software rasteriser
// on the CPU (no GPU, no X display, no VTK), so the ground truth does not rest on one
// renderer's idea of a face. It differs from the VTK renderer on purpose where a real camera
// would differ from either: per-pixel (Phong-interpolated) normals instead of Gouraud
// shading, a softer Lambert term with a little wrap-around light (skin scatters), a
// perspective-correct texture lookup with bilinear sampling, and edges anti-aliased by 2×2
// supersampling of the coverage. Same camera model and head frame as every SyntheticRenderer
// (SyntheticHead), so projectVertices lands on its pixels.
//
// Hand-written because OpenCV has no textured, depth-tested triangle rasteriser (its
// fillConvexPoly fills flat colour without depth), and the project's core must not need VTK.

#include "core/synth/synthetic_renderer.h"

namespace fc {

struct RasterOptions {
  double wrap = 0.25;          // wrap lighting: diffuse = max(0, (n·l + wrap) / (1 + wrap))
  int supersample = 2;         // coverage samples per pixel side at the face's edges
};

class RasterSyntheticRenderer final : public SyntheticRenderer {
 public:
  // Textured when the avatar has texture coordinates and a readable texture, else the
  // scene's untextured colour. Throws std::runtime_error if the texture cannot be read.
  explicit RasterSyntheticRenderer(const AvatarMesh& avatar, double headWidthMm = 0, RasterOptions options = {});

  const SyntheticHead& head() const override { return head_; }
  cv::Mat render(const Positions* deformedVertices, const HeadPose& pose, const SceneOptions& scene) override;
  // Visible = the depth buffer in the vertex's 3×3 neighbourhood is nowhere nearer than the
  // vertex by more than kVisibilityToleranceMm (the VTK renderer's rule, for the same truth).
  std::vector<bool> visibleVertices(const Positions* deformedVertices, const HeadPose& pose,
                                    const SceneOptions& scene) override;
  static constexpr double kVisibilityToleranceMm = 2.0;

  bool textured() const { return !texture_.empty(); }

 private:
  // Depth (camera z, mm; +inf = background) and, when colour is non-null, the shaded face
  // (BGR float) and its coverage (0..1) at the camera's size.
  void rasterise(const Positions* deformed, const HeadPose& pose, const SceneOptions& scene, cv::Mat& depth,
                 cv::Mat* colour, cv::Mat* coverage) const;

  SyntheticHead head_;
  RasterOptions opt_;
  cv::Mat texture_;                    // BGR CV_32FC3 in [0,1], empty = untextured
  std::vector<Eigen::Vector2d> uv_;    // per vertex, texture pixels (x right, y down)
};

}  // namespace fc
