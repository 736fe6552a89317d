#include "ui/studio/live_workspace.h"

#include "ui/studio/live_panel.h"
#include "ui/studio/live_session.h"
#include "ui/studio/live_source_view.h"
#include "ui/studio/rig_document.h"
#include "ui/studio/rig_view.h"

#include <QDockWidget>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QPushButton>

namespace fc::ui {

LiveWorkspace::LiveWorkspace(QMainWindow* window, RigView* view, RigDocument* doc)
    : QObject(window), window_(window), view_(view), doc_(doc) {
  session_ = new LiveSession(this);
  panel_ = new LivePanel;
  dock_ = new QDockWidget(window);
  dock_->setObjectName("liveDock");
  dock_->setWidget(panel_);
  dock_->setWindowTitle(tr("Live"));
  window->addDockWidget(Qt::RightDockWidgetArea, dock_);
  window->installEventFilter(this);

  connect(panel_, &LivePanel::startRequested, this, &LiveWorkspace::start);
  connect(panel_, &LivePanel::stopRequested, this, &LiveWorkspace::stop);
  connect(panel_, &LivePanel::calibrateRequested, this, [this] {
    session_->calibrate();
    emit message(tr("Calibrating: hold still with a neutral face…"), 3000);
  });
  connect(panel_, &LivePanel::redetectRequested, session_, &LiveSession::redetect);
  connect(panel_, &LivePanel::settingsChanged, this, [this] { session_->setSettings(panel_->settings()); });
  connect(panel_, &LivePanel::recordToggled, this, [this](bool on) {
    session_->setRecording(on);
    if (!on) emit message(tr("Recorded %n frames", nullptr, int(session_->take().frames.size())), 4000);
  });
  connect(panel_, &LivePanel::playTakeRequested, this, [this] {
    if (session_->take().empty()) {
      emit message(tr("Nothing recorded yet: press Record while live, or load a take."), 4000);
      return;
    }
    panel_->setRunning(false);
    view_->setMarkersVisible(false);
    session_->playTake();
  });
  connect(panel_, &LivePanel::saveTakeRequested, this, &LiveWorkspace::saveTake);
  connect(panel_, &LivePanel::loadTakeRequested, this, &LiveWorkspace::loadTake);
  connect(session_, &LiveSession::frameReady, this, &LiveWorkspace::onFrame);
  connect(session_, &LiveSession::failed, this, [this](const QString& m) {
    panel_->setRunning(session_->running());
    emit errorOccurred(m);
  });
  connect(session_, &LiveSession::finished, this, [this] {
    panel_->setRunning(false);
    emit message(tr("The source ended."), 4000);
  });
  connect(session_, &LiveSession::statsChanged, this, [this] {
    emit statsText(tr("%1 fps · %2 ms latency").arg(session_->fps(), 0, 'f', 1).arg(session_->latencyMs(), 0, 'f', 0));
  });
  connect(doc_, &RigDocument::rigChanged, this, [this] {
    if (session_->running() && doc_->hasAvatar()) session_->setRig(doc_->rig(), doc_->meshPtr());
  });
  connect(doc_, &RigDocument::avatarChanged, this, [this] {
    if (session_->running()) start();  // the new avatar is driven from its first frame
  });
}

LiveWorkspace::~LiveWorkspace() { session_->stop(); }

bool LiveWorkspace::eventFilter(QObject* o, QEvent* e) {
  if (e->type() == QEvent::LanguageChange) dock_->setWindowTitle(tr("Live"));
  return QObject::eventFilter(o, e);
}

bool LiveWorkspace::start() {
  if (!doc_->hasAvatar()) return false;
  session_->setSettings(panel_->settings());
  const bool ok = session_->start(panel_->sourceChoice(), doc_->rig(), doc_->meshPtr());
  panel_->setRunning(ok);
  if (ok) {
    view_->setMarkersVisible(false);
    dock_->raise();
    emit message(tr("Live: looking for a face…"), 3000);
  }
  return ok;
}

void LiveWorkspace::stop() {
  session_->stop();
  session_->stopPlayback();
  panel_->setRunning(false);
  panel_->setRecording(false);
  session_->setRecording(false);
  view_->showRest();
  view_->setAvatarTransform(Eigen::Affine3d::Identity());
  view_->setMarkersVisible(true);
  emit statsText(QString());
}

void LiveWorkspace::onFrame(const std::shared_ptr<const ClonedFrame>& f) {
  if (!f->image.empty()) panel_->sourceView()->setFrame(f);
  if (f->positions.rows() > 0) view_->showDeformed(f->positions);
  view_->setAvatarTransform(f->avatarTransform);
  const EulerDeg e = f->pose.euler();
  panel_->setReadout(tr("Frame %1 · %2 · yaw %3° pitch %4° roll %5° · t = (%6, %7, %8) mm")
                         .arg(f->index)
                         .arg(QString::fromUtf8(toString(f->status)))
                         .arg(e.yaw, 0, 'f', 1)
                         .arg(e.pitch, 0, 'f', 1)
                         .arg(e.roll, 0, 'f', 1)
                         .arg(f->pose.translation.x(), 0, 'f', 0)
                         .arg(f->pose.translation.y(), 0, 'f', 0)
                         .arg(f->pose.translation.z(), 0, 'f', 0));
}

void LiveWorkspace::saveTake() {
  if (session_->take().empty()) {
    emit message(tr("Nothing recorded yet."), 3000);
    return;
  }
  const QString path = QFileDialog::getSaveFileName(window_, tr("Save Take"), QString(), tr("Takes (*.take.json *.json)"));
  if (path.isEmpty()) return;
  try {
    writeTake(session_->take(), path);
    emit message(tr("Saved take %1").arg(QFileInfo(path).fileName()), 4000);
  } catch (const std::exception& e) {
    emit errorOccurred(QString::fromStdString(e.what()));
  }
}

void LiveWorkspace::loadTake() {
  const QString path = QFileDialog::getOpenFileName(window_, tr("Load Take"), QString(), tr("Takes (*.take.json *.json)"));
  if (path.isEmpty()) return;
  try {
    session_->setTake(readTake(path));
    emit message(tr("Loaded take %1 (%n frames)", nullptr, int(session_->take().frames.size())).arg(QFileInfo(path).fileName()), 4000);
  } catch (const std::exception& e) {
    emit errorOccurred(QString::fromStdString(e.what()));
  }
}

}  // namespace fc::ui
