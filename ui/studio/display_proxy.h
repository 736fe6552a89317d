#pragma once
// A lighter mesh to draw in place of a huge one. Software GL (llvmpipe) needs seconds per
// million triangles for a first render, blocking the GUI thread inside paintGL; above a
// threshold the view therefore draws a decimated copy while editing and deformation keep the
// full mesh. VTK's vtkBinnedDecimation (linear time, threaded, sparse bins) decimates with the
// input points kept, so every preview point *is* a vertex of the full mesh: positions,
// normals, colours and deformations of the preview are gathered from the full mesh by index.
// (vtkQuadricClustering, its quadric-error sibling, keeps a dense grid of quadrics: 18 s and
// gigabytes for a 900k-triangle mesh at the resolution a 250k-triangle preview needs.)
// Plain data and no GL: built on the loader's worker.
#include "core/mesh/avatar_mesh.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkPolyData;

namespace fc::ui {

struct DisplayProxy {
  vtkSmartPointer<vtkPolyData> poly;  // triangles over preview points, TCoords when the mesh has them
  std::vector<int> fullVertex;        // preview point i is vertex fullVertex[i] of the full mesh
  std::vector<int> triangles;         // 3 preview point indices per triangle (the poly's, for normals)
  int fullTriangles = 0;
};

// Meshes with more faces than this are drawn through a preview (measured in docs/reliability.md:
// llvmpipe's first render of a 900k-triangle mesh stalls the GUI thread ≈ 2.7 s, of a 210k preview
// ≈ 0.7 s; the preview is drawn instead above 400k triangles).
constexpr int kPreviewAboveTriangles = 400000;
constexpr int kPreviewTargetTriangles = 200000;

// The preview of `full` (the full mesh's polydata, as makeAvatarPolyData gives it) with about
// `targetTriangles` triangles. Linear in the mesh size.
DisplayProxy makeDisplayProxy(const AvatarMesh& mesh, vtkPolyData* full, int targetTriangles = kPreviewTargetTriangles);

// Area-weighted vertex normals of a triangle soup (xyz: points × 3 floats) into `normals`:
// the preview's own normals after a deformation, without an OpenMesh copy of its topology.
void triangleSoupNormals(const float* xyz, int points, const std::vector<int>& triangles, float* normals);

}  // namespace fc::ui
