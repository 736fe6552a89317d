#pragma once
// VtkOpenGLWidget: hosts a VTK render window inside a Qt6 QOpenGLWidget.
//
// Hand-written because Debian 12's VTK Qt module (QVTKOpenGLNativeWidget) is built for Qt5
// and would pull Qt5 into a Qt6 process. The bridge is small on purpose: VTK renders into
// the framebuffer Qt binds for the widget (vtkGenericOpenGLRenderWindow, BlitToCurrent),
// Qt events become VTK interactor events, VTK timers become QTimers. All rendering happens
// in paintGL(); anything that changes the scene calls update() (or requestRender()).

#include <QHash>
#include <QOpenGLWidget>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

class QTimer;
class vtkObject;

namespace fc::ui {

class VtkOpenGLWidget : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit VtkOpenGLWidget(QWidget* parent = nullptr);
  ~VtkOpenGLWidget() override;

  // Set the process-wide surface format VTK needs (OpenGL 3.2 core, depth, no MSAA).
  // Call before the QApplication is constructed.
  static void setDefaultSurfaceFormat();

  vtkGenericOpenGLRenderWindow* renderWindow() const { return renderWindow_; }
  vtkGenericRenderWindowInteractor* interactor() const { return interactor_; }
  vtkRenderer* renderer() const { return renderer_; }

  // Position of the last mouse event in VTK display coordinates (device pixels, y up).
  QPoint lastVtkEventPosition() const;

  // Schedule a repaint (VTK Render() happens inside paintGL).
  void requestRender() { update(); }

 signals:
  void frameRendered();  // after each VTK render, e.g. for fps counters and tests

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void keyReleaseEvent(QKeyEvent* e) override;
  void enterEvent(QEnterEvent* e) override;
  void leaveEvent(QEvent* e) override;

 private:
  void onVtkEvent(vtkObject* caller, unsigned long eventId, void* callData);
  void setEventPosition(const QPointF& pos, Qt::KeyboardModifiers mods, int repeat = 0);

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> renderWindow_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkRenderer> renderer_;
  QHash<int, QTimer*> timers_;  // VTK platform timer id → Qt timer
  int nextTimerId_ = 1;
  bool inPaint_ = false;
};

}  // namespace fc::ui
