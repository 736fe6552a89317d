#include "ui/studio/rig_view.h"

#include "ui/studio/cluster_colours.h"

#include <QLabel>
#include <QMouseEvent>

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCellPicker.h>
#include <vtkIdList.h>
#include <vtkLookupTable.h>
#include <vtkScalarBarActor.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

namespace fc::ui {

RigView::RigView(QWidget* parent) : AvatarView(parent) {
  labelLayer_ = vtkSmartPointer<vtkRenderer>::New();
  labelLayer_->SetLayer(1);
  labelLayer_->InteractiveOff();
  labelLayer_->SetActiveCamera(renderer()->GetActiveCamera());
  renderWindow()->SetNumberOfLayers(2);
  renderWindow()->AddRenderer(labelLayer_);

  // A Qt label over the GL view, not VTK text: VTK's built-in font has no Hangul (Korean UI).
  noteLabel_ = new QLabel(this);
  noteLabel_->setObjectName("viewNote");
  noteLabel_->setAttribute(Qt::WA_TransparentForMouseEvents);
  noteLabel_->setWordWrap(false);
  noteLabel_->move(10, 10);
  noteLabel_->hide();

  // The heat map's scale, sampled from the same heatColour() the vertices use.
  vtkNew<vtkLookupTable> lut;
  lut->SetNumberOfTableValues(64);
  lut->SetRange(0, 1);
  for (int i = 0; i < 64; ++i) {
    const QRgb c = heatColour(i / 63.0);
    lut->SetTableValue(i, qRed(c) / 255.0, qGreen(c) / 255.0, qBlue(c) / 255.0, 1);
  }
  lut->Build();
  heatLegend_ = vtkSmartPointer<vtkScalarBarActor>::New();
  heatLegend_->SetLookupTable(lut);
  heatLegend_->SetNumberOfLabels(3);
  heatLegend_->SetLabelFormat("%.1f");
  heatLegend_->SetOrientationToVertical();
  heatLegend_->SetPosition(0.83, 0.08);  // room on the right for its title
  heatLegend_->SetWidth(0.12);
  heatLegend_->SetHeight(0.45);
  heatLegend_->SetBarRatio(0.25);
  heatLegend_->UnconstrainedFontSizeOn();
  heatLegend_->GetLabelTextProperty()->SetFontSize(13);
  heatLegend_->GetTitleTextProperty()->SetFontSize(13);
  heatLegend_->PickableOff();
  heatLegend_->SetVisibility(false);
  labelLayer_->AddActor2D(heatLegend_);
}

void RigView::setNote(const QString& text, const QColor& colour) {
  note_ = text;
  noteLabel_->setText(text);
  noteLabel_->setStyleSheet(QStringLiteral("QLabel { color: %1; background: rgba(0, 0, 0, 120); padding: 6px; "
                                           "border-radius: 4px; font-size: 14px; }").arg(colour.name()));
  noteLabel_->adjustSize();
  noteLabel_->setVisible(!text.isEmpty());
}

void RigView::setHeatLegendVisible(bool on, const QString& title) {
  heatLegendOn_ = on;
  heatLegend_->SetTitle(title.toUtf8().constData());
  heatLegend_->SetVisibility(on);
  requestRender();
}
RigView::~RigView() = default;

void RigView::setFeatureMarkers(const std::vector<FeatureMarker>& markers) {
  markers_ = markers;
  updateMarkerActors();
  requestRender();
}

void RigView::updateMarkerActors() {
  for (auto& a : markerActors_) renderer()->RemoveActor(a);
  for (auto& a : labelActors_) labelLayer_->RemoveActor(a);
  markerActors_.clear();
  markerSpheres_.clear();
  labelActors_.clear();
  if (!avatarPolyData()) return;
  double b[6];
  avatarPolyData()->GetBounds(b);
  const double diag = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  for (const FeatureMarker& m : markers_) {
    if (m.vertex < 0 || m.vertex >= vertexCount()) continue;
    const Eigen::Vector3d p = vertexPosition(m.vertex);
    auto sphere = vtkSmartPointer<vtkSphereSource>::New();
    sphere->SetCenter(p.data());
    sphere->SetRadius(diag * (m.selected ? 0.014 : 0.009));
    sphere->SetThetaResolution(16);
    sphere->SetPhiResolution(12);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(m.colour.redF(), m.colour.greenF(), m.colour.blueF());
    actor->GetProperty()->SetAmbient(0.4);
    actor->PickableOff();  // picking goes through markers to the surface
    actor->SetVisibility(markersVisible_);
    renderer()->AddActor(actor);
    markerActors_.push_back(actor);
    markerSpheres_.push_back(sphere);

    auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
    label->SetInput(m.label.toUtf8().constData());
    label->SetPosition(p.x(), p.y() + diag * 0.018, p.z());
    label->GetTextProperty()->SetFontSize(m.selected ? 18 : 13);
    label->GetTextProperty()->SetBold(m.selected);
    label->GetTextProperty()->SetColor(1, 1, 1);
    label->GetTextProperty()->SetShadow(true);
    label->GetTextProperty()->SetJustificationToCentered();
    label->PickableOff();
    label->SetVisibility(markersVisible_);
    labelLayer_->AddActor(label);
    labelActors_.push_back(label);
  }
}

void RigView::moveFeatureMarkers() {
  if (!avatarPolyData()) return;
  double b[6];
  avatarPolyData()->GetBounds(b);
  const double dy = 0.018 * std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  size_t i = 0;
  for (const FeatureMarker& m : markers_) {
    if (m.vertex < 0 || m.vertex >= vertexCount() || i >= markerSpheres_.size()) continue;
    const Eigen::Vector3d p = vertexPosition(m.vertex);
    markerSpheres_[i]->SetCenter(p.data());
    labelActors_[i]->SetPosition(p.x(), p.y() + dy, p.z());
    ++i;
  }
  requestRender();
}

void RigView::setMarkersVisible(bool on) {
  markersVisible_ = on;
  for (auto& a : markerActors_) a->SetVisibility(on);
  for (auto& a : labelActors_) a->SetVisibility(on);
  requestRender();
}

void RigView::setVertexColours(const std::vector<QRgb>& colours) {
  vtkPolyData* poly = avatarPolyData();
  if (!poly) return;
  auto* mapper = vtkPolyDataMapper::SafeDownCast(avatarActor()->GetMapper());
  if (colours.empty() || int(colours.size()) != poly->GetNumberOfPoints()) {
    poly->GetPointData()->RemoveArray("RigColours");
    mapper->ScalarVisibilityOff();
    showTexture(true);
  } else {
    vtkNew<vtkUnsignedCharArray> c;
    c->SetName("RigColours");
    c->SetNumberOfComponents(3);
    c->SetNumberOfTuples(poly->GetNumberOfPoints());
    for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
      const QRgb q = colours[size_t(i)];
      const unsigned char rgb[3] = {static_cast<unsigned char>(qRed(q)), static_cast<unsigned char>(qGreen(q)),
                                    static_cast<unsigned char>(qBlue(q))};
      c->SetTypedTuple(i, rgb);
    }
    poly->GetPointData()->AddArray(c);
    poly->GetPointData()->SetActiveScalars("RigColours");
    mapper->SetScalarModeToUsePointData();
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
    showTexture(false);
  }
  poly->Modified();
  requestRender();
}

QPointF RigView::toDisplay(const QPoint& widgetPos) const {
  const qreal dpr = devicePixelRatioF();
  return {widgetPos.x() * dpr, (height() - 1 - widgetPos.y()) * dpr};
}

int RigView::pickVertex(const QPoint& widgetPos, Eigen::Vector3d* worldHit) {
  if (!avatarActor()) return -1;
  const QPointF d = toDisplay(widgetPos);
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.0005);
  picker->PickFromListOn();
  picker->AddPickList(avatarActor());
  if (!picker->Pick(d.x(), d.y(), 0, renderer()) || picker->GetCellId() < 0) return -1;
  double hit[3];
  picker->GetPickPosition(hit);
  const Eigen::Vector3d h(hit[0], hit[1], hit[2]);
  if (worldHit) *worldHit = h;
  // A preview's points are a subset of the vertices: the vertex meant is the full mesh's
  // nearest to the hit, not the nearest preview point.
  if (isPreview()) return nearestVertex(h);
  vtkNew<vtkIdList> ids;
  avatarPolyData()->GetCellPoints(picker->GetCellId(), ids);
  int best = -1;
  double bestD = 1e300;
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i) {
    const int v = int(ids->GetId(i));
    const double dd = (vertexPosition(v) - h).squaredNorm();
    if (dd < bestD) bestD = dd, best = v;
  }
  return best;
}

QPointF RigView::vertexToWidget(int vertex) const {
  const Eigen::Vector3d p = vertexPosition(vertex);
  renderer()->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  renderer()->WorldToDisplay();
  double d[3];
  renderer()->GetDisplayPoint(d);
  const qreal dpr = devicePixelRatioF();
  return {d[0] / dpr, height() - 1 - d[1] / dpr};
}

Eigen::Vector3d RigView::displayToWorld(double x, double y, double z) const {
  renderer()->SetDisplayPoint(x, y, z);
  renderer()->DisplayToWorld();
  double w[4];
  renderer()->GetWorldPoint(w);
  return Eigen::Vector3d(w[0], w[1], w[2]) / (w[3] != 0 ? w[3] : 1.0);
}

std::vector<int> RigView::verticesNear(const Eigen::Vector3d& p, double radius) const {
  std::vector<int> out;
  const double r2 = radius * radius;
  const int n = vertexCount();
  for (int i = 0; i < n; ++i)
    if ((vertexPosition(i) - p).squaredNorm() <= r2) out.push_back(i);
  return out;
}

int RigView::nearestVertex(const Eigen::Vector3d& p) const {
  // A linear scan: tens of ms at millions of vertices, once per click (no index to keep
  // in step with deformations).
  int best = -1;
  double bestD = 1e300;
  const int n = vertexCount();
  for (int i = 0; i < n; ++i) {
    const double d = (vertexPosition(i) - p).squaredNorm();
    if (d < bestD) bestD = d, best = i;
  }
  return best;
}

void RigView::mousePressEvent(QMouseEvent* e) {
  pressPos_ = e->pos();
  pressed_ = true;
  forwarded_ = false;
  painting_ = false;
  draggedFeature_ = -1;
  if (e->button() == Qt::LeftButton && gesture_ == Gesture::Brush && !(e->modifiers() & Qt::AltModifier)) {
    Eigen::Vector3d hit;
    if (pickVertex(e->pos(), &hit) >= 0) {
      painting_ = true;
      emit brushStroke(verticesNear(hit, brushRadius_));
      return;
    }
  }
  if (e->button() == Qt::LeftButton && gesture_ == Gesture::Navigate && !(e->modifiers() & Qt::AltModifier)) {
    movingFeature_ = markerNear(e->pos(), 7.0);  // drag a marker onto another vertex
    if (movingFeature_ >= 0) return;
  }
  if (e->button() == Qt::LeftButton && gesture_ == Gesture::TestPose) {
    draggedFeature_ = markerNear(e->pos(), 12.0);
    if (draggedFeature_ >= 0) {
      int v = -1;
      for (const FeatureMarker& m : markers_)
        if (m.feature == draggedFeature_) v = m.vertex;
      dragStartWorld_ = vertexPosition(v);
      renderer()->SetWorldPoint(dragStartWorld_.x(), dragStartWorld_.y(), dragStartWorld_.z(), 1.0);
      renderer()->WorldToDisplay();
      double d[3];
      renderer()->GetDisplayPoint(d);
      dragDepth_ = d[2];
      dragStartDisplay_ = toDisplay(e->pos());
      return;
    }
  }
  forwarded_ = true;
  AvatarView::mousePressEvent(e);
}

int RigView::markerNear(const QPoint& pos, double maxPixels) const {
  int found = -1;
  double best = maxPixels;
  for (const FeatureMarker& m : markers_) {
    if (m.vertex < 0) continue;
    const QPointF w = vertexToWidget(m.vertex);
    const double d = std::hypot(w.x() - pos.x(), w.y() - pos.y());
    if (d < best) best = d, found = m.feature;
  }
  return found;
}

void RigView::mouseMoveEvent(QMouseEvent* e) {
  if (movingFeature_ >= 0) {
    setCursor(Qt::DragMoveCursor);
    return;
  }
  if (painting_) {
    Eigen::Vector3d hit;
    if (pickVertex(e->pos(), &hit) >= 0) emit brushStroke(verticesNear(hit, brushRadius_));
    return;
  }
  if (draggedFeature_ >= 0) {
    const QPointF d = toDisplay(e->pos());
    const Eigen::Vector3d a = displayToWorld(dragStartDisplay_.x(), dragStartDisplay_.y(), dragDepth_);
    const Eigen::Vector3d b = displayToWorld(d.x(), d.y(), dragDepth_);
    emit featureDragged(draggedFeature_, b - a);
    return;
  }
  AvatarView::mouseMoveEvent(e);
}

void RigView::mouseReleaseEvent(QMouseEvent* e) {
  const bool click = pressed_ && (e->pos() - pressPos_).manhattanLength() <= 4;
  pressed_ = false;
  if (painting_) {
    painting_ = false;
    return;
  }
  if (movingFeature_ >= 0) {
    const int feature = movingFeature_;
    movingFeature_ = -1;
    unsetCursor();
    if (click) {  // a click on a marker selects its feature, like a click on its vertex
      for (const FeatureMarker& m : markers_)
        if (m.feature == feature) emit vertexClicked(m.vertex, e->modifiers());
      return;
    }
    const int v = pickVertex(e->pos());
    if (v >= 0) emit featureMoved(feature, v);
    return;
  }
  if (draggedFeature_ >= 0) {
    emit featureDragFinished(draggedFeature_);
    draggedFeature_ = -1;
    return;
  }
  if (forwarded_) AvatarView::mouseReleaseEvent(e);
  if (click && e->button() == Qt::LeftButton && gesture_ == Gesture::Navigate) {
    const int v = pickVertex(e->pos());
    if (v >= 0) emit vertexClicked(v, e->modifiers());
  }
}

}  // namespace fc::ui
