#include "ui/vtkqt/vtk_opengl_widget.h"

#include "ui/vtkqt/vtk_key_map.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QTimer>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

namespace fc::ui {

void VtkOpenGLWidget::setDefaultSurfaceFormat() {
  QSurfaceFormat fmt;
  fmt.setRenderableType(QSurfaceFormat::OpenGL);
  fmt.setVersion(3, 2);
  fmt.setProfile(QSurfaceFormat::CoreProfile);
  fmt.setDepthBufferSize(24);
  fmt.setStencilBufferSize(0);
  fmt.setAlphaBufferSize(8);
  fmt.setSamples(0);  // VTK does its own anti-aliasing (FXAA) when asked
  fmt.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  QSurfaceFormat::setDefaultFormat(fmt);
}

VtkOpenGLWidget::VtkOpenGLWidget(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(160, 120);

  renderWindow_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  renderWindow_->SetOwnContext(false);
  renderWindow_->SetFrameBlitModeToBlitToCurrent();
  renderWindow_->SetReadyForRendering(false);  // only inside paintGL
  renderWindow_->SetMultiSamples(0);
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderWindow_->AddRenderer(renderer_);

  interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  interactor_->SetRenderWindow(renderWindow_);
  interactor_->EnableRenderOff();  // renders are redirected to update() via RenderEvent
  interactor_->SetTimerEventResetsTimer(false);
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  interactor_->SetInteractorStyle(style);

  auto cb = vtkSmartPointer<vtkCallbackCommand>::New();
  cb->SetClientData(this);
  cb->SetCallback([](vtkObject* caller, unsigned long id, void* client, void* data) {
    static_cast<VtkOpenGLWidget*>(client)->onVtkEvent(caller, id, data);
  });
  for (unsigned long ev : {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent,
                           vtkCommand::WindowFrameEvent})
    renderWindow_->AddObserver(ev, cb);
  for (unsigned long ev : {vtkCommand::RenderEvent, vtkCommand::CreateTimerEvent, vtkCommand::DestroyTimerEvent})
    interactor_->AddObserver(ev, cb);
}

VtkOpenGLWidget::~VtkOpenGLWidget() {
  // Let VTK free its GL resources while Qt's context is still alive.
  makeCurrent();
  renderWindow_->Finalize();
  doneCurrent();
}

void VtkOpenGLWidget::onVtkEvent(vtkObject*, unsigned long id, void* data) {
  switch (id) {
    case vtkCommand::WindowMakeCurrentEvent:
      // Unguarded makeCurrent() rebinds Qt's FBO behind VTK's back: black image.
      if (QOpenGLContext::currentContext() != context()) makeCurrent();
      break;
    case vtkCommand::WindowIsCurrentEvent:
      *static_cast<bool*>(data) = QOpenGLContext::currentContext() == context();
      break;
    case vtkCommand::WindowFrameEvent:
      if (!inPaint_) update();
      break;
    case vtkCommand::RenderEvent:  // the interactor (camera style) wants a new frame
      update();
      break;
    case vtkCommand::CreateTimerEvent: {
      const int platformId = nextTimerId_++;
      auto* t = new QTimer(this);
      t->setSingleShot(interactor_->GetTimerEventType() == vtkRenderWindowInteractor::OneShotTimer);
      const int vtkId = interactor_->GetTimerEventId();
      connect(t, &QTimer::timeout, this, [this, vtkId] {
        interactor_->SetTimerEventId(vtkId);
        interactor_->TimerEvent();
      });
      t->start(interactor_->GetTimerEventDuration());
      timers_.insert(platformId, t);
      interactor_->SetTimerEventPlatformId(platformId);
      break;
    }
    case vtkCommand::DestroyTimerEvent:
      if (QTimer* t = timers_.take(interactor_->GetTimerEventPlatformId())) t->deleteLater();
      break;
    default:
      break;
  }
}

void VtkOpenGLWidget::initializeGL() {
  renderWindow_->SetIsCurrent(true);
  renderWindow_->OpenGLInitContext();  // GLEW init on Qt's current context
  const qreal dpr = devicePixelRatioF();
  renderWindow_->SetSize(int(width() * dpr), int(height() * dpr));
  interactor_->SetSize(int(width() * dpr), int(height() * dpr));
  interactor_->Initialize();
  interactor_->Enable();
}

void VtkOpenGLWidget::resizeGL(int w, int h) {
  const qreal dpr = devicePixelRatioF();
  const int pw = int(w * dpr), ph = int(h * dpr);
  renderWindow_->SetSize(pw, ph);
  interactor_->SetSize(pw, ph);
  interactor_->ConfigureEvent();
}

void VtkOpenGLWidget::paintGL() {
  inPaint_ = true;
  // Qt may have touched GL state (and binds its own FBO) since VTK last rendered.
  vtkOpenGLState* state = renderWindow_->GetState();
  state->Reset();
  state->ResetFramebufferBindings();
  state->Push();
  renderWindow_->SetReadyForRendering(true);
  renderWindow_->SetIsCurrent(true);
  renderWindow_->Render();
  renderWindow_->SetReadyForRendering(false);
  state->Pop();
  // Mesa leaves alpha 0 after VTK's blit; the compositor would show the widget as
  // transparent (and grabFramebuffer() as black on some stacks): force alpha to 1.
  QOpenGLFunctions* gl = context()->functions();
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl->glClearColor(0, 0, 0, 1);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  inPaint_ = false;
  emit frameRendered();
}

void VtkOpenGLWidget::setEventPosition(const QPointF& pos, Qt::KeyboardModifiers mods, int repeat) {
  const qreal dpr = devicePixelRatioF();
  interactor_->SetEventInformationFlipY(int(pos.x() * dpr + 0.5), int(pos.y() * dpr + 0.5),
                                        (mods & Qt::ControlModifier) ? 1 : 0, (mods & Qt::ShiftModifier) ? 1 : 0, 0,
                                        repeat);
  interactor_->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
}

QPoint VtkOpenGLWidget::lastVtkEventPosition() const {
  const int* p = interactor_->GetEventPosition();
  return {p[0], p[1]};
}

void VtkOpenGLWidget::mousePressEvent(QMouseEvent* e) {
  setEventPosition(e->position(), e->modifiers());
  switch (e->button()) {
    case Qt::LeftButton: interactor_->InvokeEvent(vtkCommand::LeftButtonPressEvent); break;
    case Qt::MiddleButton: interactor_->InvokeEvent(vtkCommand::MiddleButtonPressEvent); break;
    case Qt::RightButton: interactor_->InvokeEvent(vtkCommand::RightButtonPressEvent); break;
    default: break;
  }
}

void VtkOpenGLWidget::mouseDoubleClickEvent(QMouseEvent* e) {
  setEventPosition(e->position(), e->modifiers(), 1);
  if (e->button() == Qt::LeftButton) interactor_->InvokeEvent(vtkCommand::LeftButtonPressEvent);
}

void VtkOpenGLWidget::mouseReleaseEvent(QMouseEvent* e) {
  setEventPosition(e->position(), e->modifiers());
  switch (e->button()) {
    case Qt::LeftButton: interactor_->InvokeEvent(vtkCommand::LeftButtonReleaseEvent); break;
    case Qt::MiddleButton: interactor_->InvokeEvent(vtkCommand::MiddleButtonReleaseEvent); break;
    case Qt::RightButton: interactor_->InvokeEvent(vtkCommand::RightButtonReleaseEvent); break;
    default: break;
  }
}

void VtkOpenGLWidget::mouseMoveEvent(QMouseEvent* e) {
  setEventPosition(e->position(), e->modifiers());
  interactor_->InvokeEvent(vtkCommand::MouseMoveEvent);
}

void VtkOpenGLWidget::wheelEvent(QWheelEvent* e) {
  setEventPosition(e->position(), e->modifiers());
  const int dy = e->angleDelta().y();
  if (dy > 0) interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent);
  if (dy < 0) interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent);
  e->accept();
}

void VtkOpenGLWidget::keyPressEvent(QKeyEvent* e) {
  const VtkKey k = toVtkKey(*e);
  interactor_->SetKeyEventInformation((e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                      (e->modifiers() & Qt::ShiftModifier) ? 1 : 0, k.ascii, e->count(), k.keysym);
  interactor_->InvokeEvent(vtkCommand::KeyPressEvent);
  if (k.ascii) interactor_->InvokeEvent(vtkCommand::CharEvent);
  QOpenGLWidget::keyPressEvent(e);
}

void VtkOpenGLWidget::keyReleaseEvent(QKeyEvent* e) {
  const VtkKey k = toVtkKey(*e);
  interactor_->SetKeyEventInformation((e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                      (e->modifiers() & Qt::ShiftModifier) ? 1 : 0, k.ascii, e->count(), k.keysym);
  interactor_->InvokeEvent(vtkCommand::KeyReleaseEvent);
  QOpenGLWidget::keyReleaseEvent(e);
}

void VtkOpenGLWidget::enterEvent(QEnterEvent* e) {
  interactor_->InvokeEvent(vtkCommand::EnterEvent);
  QOpenGLWidget::enterEvent(e);
}

void VtkOpenGLWidget::leaveEvent(QEvent* e) {
  interactor_->InvokeEvent(vtkCommand::LeaveEvent);
  QOpenGLWidget::leaveEvent(e);
}

}  // namespace fc::ui
