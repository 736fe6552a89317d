#pragma once
// AvatarView: the studio's central 3D view — the avatar, textured when it has a texture,
// lit from the camera, with trackball orbit (left drag), pan (middle / shift+left), zoom
// (wheel / right drag) from VTK's interactor style, and a reset-camera action.
#include "core/mesh/avatar_mesh.h"
#include "ui/vtkqt/vtk_opengl_widget.h"

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkTexture.h>

namespace fc::ui {

class AvatarView : public VtkOpenGLWidget {
  Q_OBJECT
 public:
  explicit AvatarView(QWidget* parent = nullptr);
  ~AvatarView() override;

  void setAvatar(const AvatarMesh& mesh);
  // Same topology, new positions (deformation): updates points and normals only.
  void updateAvatarPositions(const AvatarMesh& mesh);
  // The per-frame fast path: n×3 positions and normals, packed floats (row i = vertex i),
  // copied straight into VTK's arrays.
  void updateAvatarPositions(const float* xyz, const float* normals, int n);
  bool hasAvatar() const { return actor_ != nullptr; }
  vtkActor* avatarActor() const { return actor_; }
  vtkPolyData* avatarPolyData() const { return poly_; }

  // Background colour of the view (also what tests compare pixels against).
  static QColor backgroundColor() { return QColor(38, 41, 48); }

 public slots:
  void resetCamera();  // frontal view of the whole avatar
  void setWireframe(bool on);

 protected:
  // Colour overlays (clusters, heat maps) replace the texture while shown.
  void showTexture(bool on);

 private:
  vtkSmartPointer<vtkTexture> texture_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkPolyData> poly_;
};

}  // namespace fc::ui
