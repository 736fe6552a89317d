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

  bool textured() const;

 private:
  struct Impl;
  SyntheticHead head_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fc
