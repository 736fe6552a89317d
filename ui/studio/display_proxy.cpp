#include "ui/studio/display_proxy.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkBinnedDecimation.h>

#include <algorithm>
#include <cmath>

namespace fc::ui {
namespace {

// Bins of a grid of cubes of side `h` over `b` that hold at least one point: on a surface
// this grows with the square of the resolution, which is what picks the final grid.
long occupiedBins(vtkPoints* pts, const double b[6], double h, int dims[3]) {
  for (int a = 0; a < 3; ++a) dims[a] = std::max(1, int(std::ceil((b[2 * a + 1] - b[2 * a]) / h)));
  std::vector<char> seen(size_t(dims[0]) * dims[1] * dims[2], 0);
  long count = 0;
  double p[3];
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i) {
    pts->GetPoint(i, p);
    size_t idx = 0;
    for (int a = 2; a >= 0; --a) idx = idx * dims[a] + size_t(std::clamp(int((p[a] - b[2 * a]) / h), 0, dims[a] - 1));
    if (!seen[idx]) seen[idx] = 1, ++count;
  }
  return count;
}

}  // namespace

DisplayProxy makeDisplayProxy(const AvatarMesh& mesh, vtkPolyData* full, int targetTriangles) {
  DisplayProxy out;
  out.fullTriangles = int(full->GetNumberOfPolys());
  double b[6];
  full->GetBounds(b);
  const double extent = std::max({b[1] - b[0], b[3] - b[2], b[5] - b[4], 1e-9});
  // A trial grid of 64 bins along the longest side; binning leaves ≈ 2 triangles per occupied
  // bin, and occupied bins scale with resolution² on a surface, so one trial is enough.
  int dims[3];
  const double h0 = extent / 64;
  const long occupied = std::max(1L, occupiedBins(full->GetPoints(), b, h0, dims));
  const double scale = std::sqrt(double(targetTriangles) / (2.0 * occupied));
  const double h = h0 / std::clamp(scale, 1.0 / 16, 64.0);
  for (int a = 0; a < 3; ++a) dims[a] = std::max(1, int(std::ceil((b[2 * a + 1] - b[2 * a]) / h)));

  vtkNew<vtkBinnedDecimation> decimate;
  decimate->SetInputData(full);
  decimate->AutoAdjustNumberOfDivisionsOff();
  decimate->SetNumberOfDivisions(dims[0], dims[1], dims[2]);
  decimate->SetPointGenerationModeToUseInputPoints();  // triangles keep the full mesh's point ids
  decimate->ProducePointDataOff();
  decimate->ProduceCellDataOff();
  decimate->Update();
  vtkPolyData* decimated = decimate->GetOutput();

  // The output still lists every input point; keep the ones its triangles use, in id order,
  // and renumber the triangles over them.
  std::vector<int> slot(size_t(full->GetNumberOfPoints()), -1);
  std::vector<int> corners;
  corners.reserve(3 * size_t(decimated->GetNumberOfPolys()));
  auto it = vtk::TakeSmartPointer(decimated->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n != 3) continue;  // the decimator emits triangles only; anything else is not drawn
    for (int k = 0; k < 3; ++k) {
      corners.push_back(int(ids[k]));
      slot[size_t(ids[k])] = 0;
    }
  }
  for (size_t v = 0; v < slot.size(); ++v)
    if (slot[v] == 0) {
      slot[v] = int(out.fullVertex.size());
      out.fullVertex.push_back(int(v));
    }
  // Collapsing a bin onto one of its points can turn a triangle over; VTK lights back faces
  // with the normal reversed, so such a triangle would show as a dark speck. Its winding is put
  // back to agree with the (smooth) vertex normals of its corners.
  for (size_t t = 0; t + 2 < corners.size(); t += 3) {
    const auto& a = mesh.mesh.point(TriMesh::VertexHandle(corners[t]));
    const auto& b = mesh.mesh.point(TriMesh::VertexHandle(corners[t + 1]));
    const auto& c = mesh.mesh.point(TriMesh::VertexHandle(corners[t + 2]));
    const auto facing = (b - a) % (c - a);  // OpenMesh: % is the cross product
    const auto smooth = mesh.mesh.normal(TriMesh::VertexHandle(corners[t])) +
                        mesh.mesh.normal(TriMesh::VertexHandle(corners[t + 1])) +
                        mesh.mesh.normal(TriMesh::VertexHandle(corners[t + 2]));
    if ((facing | smooth) < 0) std::swap(corners[t + 1], corners[t + 2]);  // | is the dot product
  }
  out.triangles.resize(corners.size());
  for (size_t i = 0; i < corners.size(); ++i) out.triangles[i] = slot[size_t(corners[i])];
  const vtkIdType m = vtkIdType(out.fullVertex.size());

  out.poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(m);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(m);
  vtkNew<vtkFloatArray> tc;
  tc->SetName("TCoords");
  tc->SetNumberOfComponents(2);
  if (mesh.hasTexCoords) tc->SetNumberOfTuples(m);
  for (vtkIdType i = 0; i < m; ++i) {
    const TriMesh::VertexHandle v(out.fullVertex[size_t(i)]);
    points->SetPoint(i, mesh.mesh.point(v).data());
    normals->SetTypedTuple(i, mesh.mesh.normal(v).data());
    if (mesh.hasTexCoords) tc->SetTypedTuple(i, mesh.mesh.texcoord2D(v).data());
  }
  out.poly->SetPoints(points);
  out.poly->GetPointData()->SetNormals(normals);
  if (mesh.hasTexCoords) out.poly->GetPointData()->SetTCoords(tc);

  vtkNew<vtkCellArray> tris;
  tris->AllocateExact(vtkIdType(out.triangles.size() / 3), vtkIdType(out.triangles.size()));
  for (size_t t = 0; t + 2 < out.triangles.size(); t += 3) {
    const vtkIdType ids[3] = {out.triangles[t], out.triangles[t + 1], out.triangles[t + 2]};
    tris->InsertNextCell(3, ids);
  }
  out.poly->SetPolys(tris);
  return out;
}

void triangleSoupNormals(const float* xyz, int points, const std::vector<int>& triangles, float* normals) {
  std::fill(normals, normals + 3 * size_t(points), 0.f);
  for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
    const float* a = xyz + 3 * size_t(triangles[t]);
    const float* b = xyz + 3 * size_t(triangles[t + 1]);
    const float* c = xyz + 3 * size_t(triangles[t + 2]);
    const float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const float w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    // The cross product's length is twice the area: summing it weights faces by area.
    const float n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) normals[3 * size_t(triangles[t + k]) + j] += n[j];
  }
  for (int i = 0; i < points; ++i) {
    float* n = normals + 3 * size_t(i);
    const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 0) n[0] /= len, n[1] /= len, n[2] /= len;
  }
}

}  // namespace fc::ui
