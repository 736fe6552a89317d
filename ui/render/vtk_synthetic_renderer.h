#pragma once
// The VTK implementation of fc::SyntheticRenderer: one offscreen vtkRenderWindow, reused for
// every frame (creating a GL context costs far more than drawing a 468-vertex face), with a
// pinhole camera that reproduces fc::PinholeCamera exactly, so SyntheticHead::projectVertices
// lands on the rendered pixels. VTK only — no Qt — and VTK stays behind a pimpl so users of
// this header do not compile VTK's headers. Needs an X display (run under `xvfb-run -a`).

#include "core/synth/synthetic_renderer.h"

#include <memory>

namespace fc {

class VtkSyntheticRenderer final : public SyntheticRenderer {
 public:
  // Textured if the avatar has texture coordinates and a readable texture (the astronaut
  // face), else a flat-coloured shaded surface (Suzanne). headWidthMm: see SyntheticHead.
  // Throws std::runtime_error if the texture cannot be read.
  explicit VtkSyntheticRenderer(const AvatarMesh& avatar, double headWidthMm = 0);
  ~VtkSyntheticRenderer() override;
  VtkSyntheticRenderer(const VtkSyntheticRenderer&) = delete;
  VtkSyntheticRenderer& operator=(const VtkSyntheticRenderer&) = delete;

  const SyntheticHead& head() const override { return head_; }
  cv::Mat render(const Positions* deformedVertices, const HeadPose& pose, const SceneOptions& scene) override;
  // A vertex is visible when the depth buffer, anywhere in its 3×3 pixel neighbourhood, is not
  // nearer than the vertex by more than kVisibilityToleranceMm (lenient at silhouette edges,
  // where a vertex's own pixel may belong to the background or to a neighbouring triangle).
  std::vector<bool> visibleVertices(const Positions* deformedVertices, const HeadPose& pose,
                                    const SceneOptions& scene) override;
  static constexpr double kVisibilityToleranceMm = 2.0;

  bool textured() const;

 private:
  struct Impl;
  // Uploads the vertices, sets camera and light, renders into the back buffer.
  void draw(const Positions* deformedVertices, const HeadPose& pose, const SceneOptions& scene);
  // The depth buffer after draw(), top row first (OpenCV order), values in [0, 1].
  cv::Mat readDepth(int width, int height);

  SyntheticHead head_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fc
