#pragma once
// RigView: the avatar view with the rig drawn on it — feature-point markers with their
// MPEG-4 labels, vertices coloured by cluster or by one cluster's influence — and the
// mouse gestures of rig authoring: click a vertex (assign), paint vertices (brush), drag a
// feature marker (test pose). A drag that starts elsewhere still orbits the camera.
#include "ui/studio/avatar_view.h"

#include <QColor>
#include <QRgb>

#include <Eigen/Core>
#include <vector>

class vtkActor;
class vtkBillboardTextActor3D;
class vtkScalarBarActor;
class vtkSphereSource;
class QLabel;

namespace fc::ui {

struct FeatureMarker {
  int feature = -1;      // index in extendedFeaturePoints()
  int vertex = -1;
  QColor colour;
  QString label;         // e.g. "3.12"
  bool selected = false;
};

class RigView : public AvatarView {
  Q_OBJECT
 public:
  enum class Gesture { Navigate, Brush, TestPose };

  explicit RigView(QWidget* parent = nullptr);
  ~RigView() override;

  // Markers sit on `positions` (the rest mesh, or the deformed one in test-pose mode).
  void setFeatureMarkers(const std::vector<FeatureMarker>& markers);
  // Move the markers to where their vertices are now (after a deformation): no new actors.
  void moveFeatureMarkers();
  void setMarkersVisible(bool on);
  bool markersVisible() const { return markersVisible_; }
  // Text in the view's top-left corner (guidance, the points still to place); empty hides it.
  void setNote(const QString& text, const QColor& colour = QColor(255, 255, 255));
  QString note() const { return note_; }
  // The influence heat map's colour scale (0 = does not move … 1 = moves with the point).
  void setHeatLegendVisible(bool on, const QString& title = QString());
  bool heatLegendVisible() const { return heatLegendOn_; }
  // One colour per drawn point (vertex displayedVertices()[i] in a preview, vertex i
  // otherwise); empty = show the texture (or clay).
  void setVertexColours(const std::vector<QRgb>& colours);
  void setGesture(Gesture g) { gesture_ = g; }
  Gesture gesture() const { return gesture_; }
  void setBrushRadius(double worldUnits) { brushRadius_ = worldUnits; }
  double brushRadius() const { return brushRadius_; }

  // Visible-surface pick (vtkCellPicker, then the closest vertex of the picked triangle).
  // Widget coordinates (logical pixels). -1 when nothing is under the cursor.
  int pickVertex(const QPoint& widgetPos, Eigen::Vector3d* worldHit = nullptr);
  // Where a vertex appears in widget coordinates (logical pixels, y down).
  QPointF vertexToWidget(int vertex) const;

 signals:
  void vertexClicked(int vertex, Qt::KeyboardModifiers mods);
  void brushStroke(const std::vector<int>& vertices);
  void featureDragged(int feature, const Eigen::Vector3d& worldDisplacement);  // from drag start
  void featureDragFinished(int feature);
  // Navigate gesture: a marker was dragged and dropped onto another vertex (move a correspondence).
  void featureMoved(int feature, int vertex);

 protected:
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;

 private:
  void updateMarkerActors();
  int markerNear(const QPoint& widgetPos, double maxPixels) const;
  std::vector<int> verticesNear(const Eigen::Vector3d& p, double radius) const;
  int nearestVertex(const Eigen::Vector3d& p) const;
  Eigen::Vector3d displayToWorld(double x, double y, double z) const;
  QPointF toDisplay(const QPoint& widgetPos) const;  // VTK display coords (device px, y up)

  vtkSmartPointer<vtkRenderer> labelLayer_;  // layer 1, same camera: labels never hidden by the face
  Gesture gesture_ = Gesture::Navigate;
  bool markersVisible_ = true;
  double brushRadius_ = 6.0;
  std::vector<FeatureMarker> markers_;
  std::vector<vtkSmartPointer<vtkActor>> markerActors_;
  std::vector<vtkSmartPointer<vtkSphereSource>> markerSpheres_;
  std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> labelActors_;
  QLabel* noteLabel_ = nullptr;
  vtkSmartPointer<vtkScalarBarActor> heatLegend_;
  QString note_;
  bool heatLegendOn_ = false;

  QPoint pressPos_;
  bool pressed_ = false;
  bool forwarded_ = false;    // this press went to VTK (camera)
  bool painting_ = false;
  int draggedFeature_ = -1;
  int movingFeature_ = -1;  // Navigate: marker being dragged to a new vertex
  Eigen::Vector3d dragStartWorld_ = Eigen::Vector3d::Zero();
  double dragDepth_ = 0;      // display z of the dragged marker
  QPointF dragStartDisplay_;
};

}  // namespace fc::ui
