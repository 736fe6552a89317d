#include "ui/studio/avatar_polydata.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkImageReader2.h>
#include <vtkImageReader2Factory.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTexture.h>

namespace fc::ui {

vtkSmartPointer<vtkPolyData> makeAvatarPolyData(const AvatarMesh& m) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(m.vertexCount());
  poly->SetPoints(points);
  vtkNew<vtkCellArray> tris;
  tris->AllocateExact(m.faceCount(), 3 * m.faceCount());
  for (auto f : m.mesh.faces()) {
    vtkIdType ids[3];
    int k = 0;
    for (auto v : m.mesh.fv_range(f)) ids[k++] = v.idx();
    tris->InsertNextCell(3, ids);
  }
  poly->SetPolys(tris);
  if (m.hasTexCoords) {
    vtkNew<vtkFloatArray> tc;
    tc->SetName("TCoords");
    tc->SetNumberOfComponents(2);
    tc->SetNumberOfTuples(m.vertexCount());
    for (auto v : m.mesh.vertices()) {
      const auto t = m.mesh.texcoord2D(v);
      tc->SetTypedTuple(v.idx(), t.data());
    }
    poly->GetPointData()->SetTCoords(tc);
  }
  updateAvatarPoints(poly, m);
  return poly;
}

void updateAvatarPoints(vtkPolyData* poly, const AvatarMesh& m) {
  vtkPoints* points = poly->GetPoints();
  auto* normals = vtkFloatArray::SafeDownCast(poly->GetPointData()->GetNormals());
  if (!normals) {
    auto n = vtkSmartPointer<vtkFloatArray>::New();
    n->SetName("Normals");
    n->SetNumberOfComponents(3);
    n->SetNumberOfTuples(m.vertexCount());
    poly->GetPointData()->SetNormals(n);
    normals = n;
  }
  for (auto v : m.mesh.vertices()) {
    points->SetPoint(v.idx(), m.mesh.point(v).data());
    normals->SetTypedTuple(v.idx(), m.mesh.normal(v).data());
  }
  points->Modified();
  normals->Modified();
}

vtkSmartPointer<vtkTexture> loadAvatarTexture(const AvatarMesh& m) {
  if (m.texturePath.empty()) return nullptr;
  vtkNew<vtkImageReader2Factory> factory;
  vtkSmartPointer<vtkImageReader2> reader;
  reader.TakeReference(factory->CreateImageReader2(m.texturePath.string().c_str()));
  if (!reader) return nullptr;
  reader->SetFileName(m.texturePath.string().c_str());
  reader->Update();
  if (!reader->GetOutput() || reader->GetOutput()->GetNumberOfPoints() == 0) return nullptr;
  auto tex = vtkSmartPointer<vtkTexture>::New();
  tex->SetInputConnection(reader->GetOutputPort());
  tex->InterpolateOn();
  tex->MipmapOn();
  tex->SetColorModeToDirectScalars();
  return tex;
}

}  // namespace fc::ui
