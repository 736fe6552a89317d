#pragma once
// AvatarMesh (OpenMesh) → vtkPolyData (points, triangles, normals, texture coordinates),
// and the avatar's texture as a vtkTexture. The studio's views draw only through these.
#include "core/mesh/avatar_mesh.h"

#include <vtkSmartPointer.h>

class vtkPolyData;
class vtkTexture;

namespace fc::ui {

vtkSmartPointer<vtkPolyData> makeAvatarPolyData(const AvatarMesh& mesh);

// Update only the point coordinates and normals (same topology): the per-frame path for
// deformation, cheaper than rebuilding the polydata.
void updateAvatarPoints(vtkPolyData* poly, const AvatarMesh& mesh);

// nullptr when the mesh has no texture or the image cannot be read.
vtkSmartPointer<vtkTexture> loadAvatarTexture(const AvatarMesh& mesh);

}  // namespace fc::ui
