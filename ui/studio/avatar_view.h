#pragma once
// AvatarView: the studio's central 3D view — the avatar, textured when it has a texture,
// lit from the camera, with trackball orbit (left drag), pan (middle / shift+left), zoom
// (wheel / right drag) from VTK's interactor style, and a reset-camera action.
#include "core/mesh/avatar_mesh.h"
#include "ui/vtkqt/vtk_opengl_widget.h"

#include <memory>

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkTexture.h>

namespace fc::ui {

// What setAvatar builds from a mesh before anything is drawn: the VTK polydata and the view's
// two copies of the mesh. Plain data, no GL: made on the loader's worker for big meshes
// (seconds at millions of vertices), then handed to setAvatar on the GUI thread.
struct PreparedAvatar {
  std::unique_ptr<AvatarMesh> posed, rest;
  vtkSmartPointer<vtkPolyData> poly;
  static std::shared_ptr<PreparedAvatar> make(const AvatarMesh& mesh);
};

class AvatarView : public VtkOpenGLWidget {
  Q_OBJECT
 public:
  explicit AvatarView(QWidget* parent = nullptr);
  ~AvatarView() override;

  void setAvatar(const AvatarMesh& mesh);
  // The same with the heavy part already made (PreparedAvatar::make(mesh)); `prepared` is used up.
  void setAvatar(const AvatarMesh& mesh, PreparedAvatar&& prepared);
  // Same topology, new positions (deformation): updates points and normals only.
  void updateAvatarPositions(const AvatarMesh& mesh);
  // The per-frame fast path: n×3 positions and normals, packed floats (row i = vertex i),
  // copied straight into VTK's arrays.
  void updateAvatarPositions(const float* xyz, const float* normals, int n);
  // Show the avatar deformed to `positions` (N×3 float, the mesh frame): normals are
  // recomputed on a private copy of the topology. Returns false if N does not match.
  bool showDeformed(const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>& positions);
  void showRest();  // back to the loaded shape
  // Rigid transform of the avatar (head pose in the live view); identity = as modelled.
  void setAvatarTransform(const Eigen::Affine3d& t);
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
  std::unique_ptr<AvatarMesh> posed_;  // topology copy for normals of deformed frames
  std::unique_ptr<AvatarMesh> rest_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkPolyData> poly_;
};

}  // namespace fc::ui
