#pragma once
// AvatarView: the studio's central 3D view — the avatar, textured when it has a texture,
// lit from the camera, with trackball orbit (left drag), pan (middle / shift+left), zoom
// (wheel / right drag) from VTK's interactor style, and a reset-camera action.
#include "core/mesh/avatar_mesh.h"
#include "ui/studio/display_proxy.h"
#include "ui/vtkqt/vtk_opengl_widget.h"

#include <memory>

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkTexture.h>

namespace fc::ui {

// What setAvatar builds from a mesh before anything is drawn: the VTK polydata and the view's
// two copies of the mesh. Plain data, no GL: made on the loader's worker for big meshes
// (seconds at millions of vertices), then handed to setAvatar on the GUI thread. Above
// previewThreshold() faces the polydata is a preview (display_proxy.h) and `posed` is unused.
struct PreparedAvatar {
  std::unique_ptr<AvatarMesh> posed, rest;
  vtkSmartPointer<vtkPolyData> poly;
  std::shared_ptr<DisplayProxy> preview;  // set when poly is a preview of the mesh
  static std::shared_ptr<PreparedAvatar> make(const AvatarMesh& mesh);
  // Faces above which the view draws a preview (kPreviewAboveTriangles; tests lower it).
  static int previewThreshold();
  static void setPreviewThreshold(int faces);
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
  // The full mesh's vertices, wherever they are drawn (rest or deformed): what markers,
  // picking and brushes use, so a preview changes nothing about which vertex is meant.
  int vertexCount() const;
  Eigen::Vector3d vertexPosition(int vertex) const;
  // Preview (display_proxy.h): which full vertex each drawn point is; empty when the whole
  // mesh is drawn (point i = vertex i). Per-point colours follow this order.
  bool isPreview() const { return !displayToFull_.empty(); }
  const std::vector<int>& displayedVertices() const { return displayToFull_; }
  int drawnTriangles() const;
  int fullTriangles() const { return fullTriangles_; }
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
  // Preview mode only: the drawn points' full vertices, the preview's triangles, and the
  // full mesh's last deformed positions (vertexPosition while deformed).
  std::vector<int> displayToFull_;
  std::vector<int> previewTriangles_;
  int fullTriangles_ = 0;
  Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> fullPosed_;
  bool deformed_ = false;
  void gatherIntoPreview(const float* xyz, const float* normals);  // full N×3 → drawn points
};

}  // namespace fc::ui
