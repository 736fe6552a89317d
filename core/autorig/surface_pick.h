#pragma once
// The visible surface under a pixel of a render: the ray through the pixel (the renderer's own
// pinhole camera) against every triangle of the posed mesh, nearest hit first. The renderer
// keeps its depth buffer to itself, so the pick recomputes it exactly for the few pixels that
// matter (16 feature points per view) instead of rasterising an id buffer.

#include "core/synth/synthetic_head.h"

#include <Eigen/Core>

#include <optional>

namespace fc {

struct SurfaceHit {
  int triangle = -1;
  Eigen::Vector3d camera;   // hit point, camera frame (mm)
  Eigen::Vector3d mesh;     // the same point in the mesh file's frame (mesh units)
  double depth = 0;         // camera z (mm)
  bool frontFacing = true;  // the triangle's winding-outward side faces the camera
};

// Projected triangles of one view, kept so many pixels can be picked for one projection.
class SurfacePicker {
 public:
  SurfacePicker(const SyntheticHead& head, const HeadPose& pose, const PinholeCamera& camera);
  // Nearest surface point along the ray through pixel (x, y) (OpenCV convention: pixel centres
  // at integer coordinates, as projectVertices), or nullopt when the ray misses the mesh.
  std::optional<SurfaceHit> pick(double x, double y) const;

 private:
  const SyntheticHead& head_;
  HeadPose pose_;
  PinholeCamera camera_;
  Positions cam_;                   // camera-frame vertices
  Eigen::MatrixXf box_;             // per triangle: min x, min y, max x, max y (pixels)
};

// Index of the mesh vertex nearest to a mesh-frame point (brute force: one pass over N).
int nearestVertex(const Positions& meshVertices, const Eigen::Vector3d& point);

}  // namespace fc
