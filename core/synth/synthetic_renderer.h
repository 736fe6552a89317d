#pragma once
// The synthetic ground-truth renderer, as core/ sees it. core/ defines the interface; the
// implementation that actually draws (VTK, offscreen) lives in ui/render (fc_render), so
// core/ stays free of VTK and Qt. Trackers and the cloning work take a SyntheticRenderer&
// and never know which backend drew the frame.

#include "core/synth/motion_script.h"
#include "core/synth/synthetic_head.h"

#include <opencv2/core.hpp>

#include <vector>

namespace fc {

// What surrounds the head in one frame. Lighting is one directional key light fixed in the
// camera frame plus an ambient term, so a "lighting change" is a change of these numbers.
struct SceneOptions {
  PinholeCamera camera = PinholeCamera::forImage(640, 480);
  cv::Mat background;                    // BGR CV_8UC3, camera-sized; empty = flat grey
  double lightGain = 1.0;                // scales the key light's intensity
  double lightAzimuthDeg = kDefaultLightAzimuthDeg;       // key light direction: from the camera's left (−) / right (+)
  double lightElevationDeg = 25.0;       // ... and from above (+)
  double ambient = 0.35;                 // ambient share of the surface colour (0..1)
  cv::Vec3b untexturedColour{150, 170, 205};  // BGR surface colour when the avatar has no texture
};

class SyntheticRenderer {
 public:
  virtual ~SyntheticRenderer() = default;

  // The geometry being drawn (rest vertices, head frame, projection helpers).
  virtual const SyntheticHead& head() const = 0;

  // Draw the head over scene.background. deformedVertices: mesh-frame positions, one row per
  // avatar vertex (an expression to show), or null for the rest shape. Returns a new BGR
  // CV_8UC3 image of scene.camera's size; calling it again does not alter earlier results.
  virtual cv::Mat render(const Positions* deformedVertices, const HeadPose& pose, const SceneOptions& scene) = 0;

  // Which vertices the camera sees (not hidden by the head itself, inside the image) for the
  // same arguments: the depth test of a render. The occluder is not part of this (see
  // SynthFrame::occluder); true feature positions at large rotations need it.
  virtual std::vector<bool> visibleVertices(const Positions* deformedVertices, const HeadPose& pose,
                                            const SceneOptions& scene) = 0;

  // True image positions of the vertices for the same arguments (the renderer's own camera
  // model, so they land on the rendered pixels).
  ImagePoints projectVertices(const Positions* deformedVertices, const HeadPose& pose,
                              const PinholeCamera& camera) const {
    return head().projectVertices(deformedVertices, pose, camera);
  }
};

}  // namespace fc
