#include "ui/studio/avatar_view.h"

#include "ui/studio/avatar_polydata.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <algorithm>
#include <atomic>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>

namespace fc::ui {

AvatarView::AvatarView(QWidget* parent) : VtkOpenGLWidget(parent) {
  const QColor bg = backgroundColor();
  renderer()->SetBackground(bg.redF(), bg.greenF(), bg.blueF());
  renderer()->SetUseFXAA(true);
}

AvatarView::~AvatarView() = default;

namespace {
std::atomic<int> previewAbove{kPreviewAboveTriangles};
}

int PreparedAvatar::previewThreshold() { return previewAbove; }
void PreparedAvatar::setPreviewThreshold(int faces) { previewAbove = faces; }

std::shared_ptr<PreparedAvatar> PreparedAvatar::make(const AvatarMesh& mesh) {
  auto p = std::make_shared<PreparedAvatar>();
  p->rest = std::make_unique<AvatarMesh>(mesh);
  p->poly = makeAvatarPolyData(mesh);
  if (mesh.faceCount() > previewThreshold()) {
    // The full polydata is only the decimator's input; the preview replaces it (memory too).
    p->preview = std::make_shared<DisplayProxy>(makeDisplayProxy(mesh, p->poly));
    p->poly = p->preview->poly;
  } else {
    p->posed = std::make_unique<AvatarMesh>(mesh);
  }
  return p;
}

void AvatarView::setAvatar(const AvatarMesh& mesh) { setAvatar(mesh, std::move(*PreparedAvatar::make(mesh))); }

void AvatarView::setAvatar(const AvatarMesh& mesh, PreparedAvatar&& prepared) {
  if (actor_) renderer()->RemoveActor(actor_);
  posed_ = std::move(prepared.posed);
  rest_ = std::move(prepared.rest);
  poly_ = std::move(prepared.poly);
  displayToFull_.clear();
  previewTriangles_.clear();
  fullTriangles_ = mesh.faceCount();
  fullPosed_.resize(0, 3);
  deformed_ = false;
  if (prepared.preview) {
    displayToFull_ = std::move(prepared.preview->fullVertex);
    previewTriangles_ = std::move(prepared.preview->triangles);
  }
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly_);
  actor_ = vtkSmartPointer<vtkActor>::New();
  actor_->SetMapper(mapper);
  texture_ = loadAvatarTexture(mesh);
  if (texture_) {
    actor_->SetTexture(texture_);
    actor_->GetProperty()->SetColor(1, 1, 1);
    actor_->GetProperty()->SetAmbient(0.35);
    actor_->GetProperty()->SetDiffuse(0.7);
  } else {
    actor_->GetProperty()->SetColor(0.68, 0.71, 0.76);  // cool grey clay: never mistaken for skin texture
    actor_->GetProperty()->SetSpecular(0.2);
    actor_->GetProperty()->SetSpecularPower(20);
  }
  renderer()->AddActor(actor_);
  resetCamera();
}

int AvatarView::vertexCount() const { return rest_ ? rest_->vertexCount() : 0; }

int AvatarView::drawnTriangles() const { return poly_ ? int(poly_->GetNumberOfPolys()) : 0; }

Eigen::Vector3d AvatarView::vertexPosition(int v) const {
  if (isPreview()) {
    if (deformed_) return fullPosed_.row(v).transpose().cast<double>();
    const auto& q = rest_->mesh.point(TriMesh::VertexHandle(v));
    return {q[0], q[1], q[2]};
  }
  double p[3];
  poly_->GetPoint(v, p);
  return {p[0], p[1], p[2]};
}

void AvatarView::gatherIntoPreview(const float* xyz, const float* normals) {
  auto* pts = vtkFloatArray::SafeDownCast(poly_->GetPoints()->GetData());
  auto* nrm = vtkFloatArray::SafeDownCast(poly_->GetPointData()->GetNormals());
  float* p = pts->GetPointer(0);
  float* n = nrm->GetPointer(0);
  for (size_t i = 0; i < displayToFull_.size(); ++i) {
    const size_t v = size_t(displayToFull_[i]);
    std::copy(xyz + 3 * v, xyz + 3 * v + 3, p + 3 * i);
    if (normals) std::copy(normals + 3 * v, normals + 3 * v + 3, n + 3 * i);
  }
  // Without the full mesh's normals (a deformed frame) the preview computes its own.
  if (!normals) triangleSoupNormals(p, int(displayToFull_.size()), previewTriangles_, n);
  pts->Modified();
  nrm->Modified();
  poly_->GetPoints()->Modified();
  poly_->Modified();
  requestRender();
}

void AvatarView::updateAvatarPositions(const AvatarMesh& mesh) {
  if (!poly_) return;
  if (isPreview()) {
    static_assert(sizeof(TriMesh::Point) == 3 * sizeof(float), "packed points");
    if (&mesh == rest_.get()) {
      deformed_ = false;
    } else {
      fullPosed_ = mesh.positions().cast<float>();
      deformed_ = true;
    }
    gatherIntoPreview(&mesh.mesh.point(TriMesh::VertexHandle(0))[0], &mesh.mesh.normal(TriMesh::VertexHandle(0))[0]);
    return;
  }
  updateAvatarPoints(poly_, mesh);
  poly_->Modified();
  requestRender();
}

void AvatarView::updateAvatarPositions(const float* xyz, const float* normals, int n) {
  if (poly_ && isPreview() && n == vertexCount()) {
    fullPosed_ = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>>(xyz, n, 3);
    deformed_ = true;
    gatherIntoPreview(xyz, normals);
    return;
  }
  if (!poly_ || poly_->GetNumberOfPoints() != n) return;
  auto* pts = vtkFloatArray::SafeDownCast(poly_->GetPoints()->GetData());
  auto* nrm = vtkFloatArray::SafeDownCast(poly_->GetPointData()->GetNormals());
  if (!pts || !nrm) return;
  std::copy(xyz, xyz + 3 * size_t(n), pts->GetPointer(0));
  std::copy(normals, normals + 3 * size_t(n), nrm->GetPointer(0));
  pts->Modified();
  nrm->Modified();
  poly_->GetPoints()->Modified();
  poly_->Modified();
  requestRender();
}

bool AvatarView::showDeformed(const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>& p) {
  if (isPreview()) {
    if (p.rows() != vertexCount()) return false;
    fullPosed_ = p;
    deformed_ = true;
    gatherIntoPreview(p.data(), nullptr);  // the preview's own normals: O(preview), not O(mesh)
    return true;
  }
  if (!posed_ || p.rows() != posed_->vertexCount()) return false;
  TriMesh& m = posed_->mesh;
  // OpenMesh keeps points as packed Vec3f: copy the frame in, let it recompute normals.
  static_assert(sizeof(TriMesh::Point) == 3 * sizeof(float), "packed points");
  std::copy(p.data(), p.data() + p.size(), &m.point(TriMesh::VertexHandle(0))[0]);
  m.update_normals();
  updateAvatarPositions(p.data(), &m.normal(TriMesh::VertexHandle(0))[0], int(m.n_vertices()));
  return true;
}

void AvatarView::showRest() {
  if (rest_) updateAvatarPositions(*rest_);
}

void AvatarView::setAvatarTransform(const Eigen::Affine3d& t) {
  if (!actor_) return;
  vtkNew<vtkMatrix4x4> m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m->SetElement(r, c, t.matrix()(r, c));
  actor_->SetUserMatrix(m);
  requestRender();
}

void AvatarView::resetCamera() {
  // Avatars face +Z with +Y up (the default avatar's convention): look at them from the front.
  vtkCamera* cam = renderer()->GetActiveCamera();
  cam->SetFocalPoint(0, 0, 0);
  cam->SetPosition(0, 0, 1);
  cam->SetViewUp(0, 1, 0);
  // Frame the avatar only: overlays (markers, labels) must not change the framing.
  if (actor_) renderer()->ResetCamera(actor_->GetBounds());
  else renderer()->ResetCamera();
  cam->Zoom(1.15);
  renderer()->ResetCameraClippingRange();
  requestRender();
}

void AvatarView::showTexture(bool on) {
  if (!actor_ || !texture_) return;
  actor_->SetTexture(on ? texture_.Get() : nullptr);
  // Without the texture the vertex colours are shown as they are (white material).
  requestRender();
}

void AvatarView::setWireframe(bool on) {
  if (!actor_) return;
  if (on)
    actor_->GetProperty()->SetRepresentationToWireframe();
  else
    actor_->GetProperty()->SetRepresentationToSurface();
  requestRender();
}

}  // namespace fc::ui
