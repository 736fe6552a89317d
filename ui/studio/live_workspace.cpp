#include "ui/studio/live_workspace.h"

#include "ui/studio/live_panel.h"
#include "ui/studio/live_session.h"
#include "ui/studio/live_source_view.h"
#include "ui/studio/rig_document.h"
#include "ui/studio/rig_view.h"
#include "ui/studio/studio_files.h"
#include "ui/studio/take_export_actions.h"

#include <QAction>
#include <QDateTime>
#include <QDockWidget>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QPushButton>
#include <QSettings>

namespace fc::ui {

LiveWorkspace::LiveWorkspace(QMainWindow* window, RigView* view, RigDocument* doc)
    : QObject(window), window_(window), view_(view), doc_(doc) {
  session_ = new LiveSession(this);
  panel_ = new LivePanel;
  dock_ = new QDockWidget(window);
  dock_->setObjectName("liveDock");
  dock_->setWidget(panel_);
  window->addDockWidget(Qt::RightDockWidgetArea, dock_);
  window->installEventFilter(this);

  auto action = [&](const char* name, Qt::Key key, QPushButton* button) {
    auto* a = new QAction(window);
    a->setObjectName(name);
    a->setShortcut(QKeySequence(key));
    a->setShortcutContext(Qt::WindowShortcut);
    window->addAction(a);  // heard while the dock is hidden behind another tab
    connect(a, &QAction::triggered, this, [this, button] {
      if (!button->isEnabled()) {
        emit message(tr("%1 works while live: press Start (F5) first.").arg(button->text()), 4000);
        return;
      }
      dock_->show();
      dock_->raise();
      button->click();
    });
    return a;
  };
  exporter_ = new TakeExportActions(window, session_, doc_);
  connect(exporter_, &TakeExportActions::message, this, &LiveWorkspace::message);
  connect(exporter_, &TakeExportActions::errorOccurred, this, &LiveWorkspace::errorOccurred);
  startAct_ = action("liveStartAction", Qt::Key_F5, panel_->startButton());
  calibrateAct_ = action("liveCalibrateAction", Qt::Key_F6, panel_->calibrateButton());
  recordAct_ = action("liveRecordAction", Qt::Key_F7, panel_->recordButton());
  retranslate();

  statusTick_.setInterval(100);
  connect(&statusTick_, &QTimer::timeout, this, &LiveWorkspace::updateStatusLine);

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
    if (on) {
      recordClock_.start();
      if (!session_->running())
        emit message(tr("Recording starts with the first live frame: press Start (F5)."), 4000);
    } else {
      emit message(tr("Recorded %n frames", nullptr, int(session_->take().frames.size())), 4000);
    }
    updateStatusLine();
  });
  connect(panel_, &LivePanel::playTakeRequested, this, [this] {
    if (session_->take().empty()) {
      emit message(tr("Nothing recorded yet: press Record while live, or load a take."), 4000);
      return;
    }
    panel_->setRunning(false);
    panel_->setRecording(false);
    session_->setRecording(false);
    if (!session_->playTake()) return;
    playbackTotal_ = int(session_->take().frames.size());
    playbackShown_ = 0;
    emit liveChanged(true);
    updateStatusLine();
  });
  connect(panel_, &LivePanel::saveTakeRequested, this, &LiveWorkspace::saveTake);
  connect(panel_, &LivePanel::loadTakeRequested, this, &LiveWorkspace::loadTake);
  connect(session_, &LiveSession::frameReady, this, &LiveWorkspace::onFrame);
  // Streams what the view shows (the newest frame; frames the GUI skipped are not sent).
  connect(session_, &LiveSession::frameReady, exporter_,
          [this](const std::shared_ptr<const ClonedFrame>& f) { exporter_->onFrame(*f); });
  connect(session_, &LiveSession::failed, this, [this](const QString& m) {
    if (!session_->running() && !session_->playing()) backToAuthoring(tr("Live stopped."));
    emit errorOccurred(m);
  });
  connect(session_, &LiveSession::finished, this, [this] {
    const bool wasPlayback = playbackTotal_ > 0;
    backToAuthoring(wasPlayback ? tr("The take ended.") : tr("%1 ended.").arg(session_->sourceName()));
    emit message(wasPlayback ? tr("The take ended (%n frames).", nullptr, playbackShown_)
                             : tr("%1 ended.").arg(session_->sourceName()), 4000);
  });
  connect(session_, &LiveSession::statsChanged, this, [this] {
    emit statsText(tr("%1 fps · %2 ms latency").arg(session_->fps(), 0, 'f', 1).arg(session_->latencyMs(), 0, 'f', 0));
  });
  connect(doc_, &RigDocument::rigChanged, this, [this] {
    if (session_->running() && doc_->hasAvatar() && doc_->rig().featureCount() > 0)
      session_->setRig(doc_->rig(), doc_->meshPtr());
  });
  connect(doc_, &RigDocument::avatarChanged, this, [this] {
    if (session_->running() || session_->playing()) {
      // The new avatar is driven from its first frame — if its rig can drive anything.
      if (doc_->rig().featureCount() > 0) start();
      else stop(), start();  // stops, and says why Live cannot run on it
    }
  });
}

LiveWorkspace::~LiveWorkspace() { session_->stop(); }

bool LiveWorkspace::eventFilter(QObject* o, QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  return QObject::eventFilter(o, e);
}

void LiveWorkspace::retranslate() {
  dock_->setWindowTitle(tr("Live"));
  startAct_->setText(tr("&Start / Stop Live"));
  calibrateAct_->setText(tr("&Calibrate Neutral Face"));
  recordAct_->setText(tr("&Record Take"));
  exporter_->retranslate();
}

bool LiveWorkspace::start() {
  if (!doc_->hasAvatar()) return false;
  if (doc_->rig().featureCount() == 0) {
    // An avatar without landmarks has no rig yet: say what to do instead of the RBF's
    // "no centres" error box.
    const QString why = tr("Live needs feature points on the avatar. In the Correspondences dock select a point, "
                           "then click where it sits on the face; assign the 12 major points, then press Start (F5).");
    panel_->sourceView()->clear(tr("This avatar has no feature points yet."));
    panel_->setRunning(false);
    emit message(why, 10000);
    return false;
  }
  session_->setSettings(panel_->settings());
  const bool ok = session_->start(panel_->sourceChoice(), doc_->rig(), doc_->meshPtr());
  panel_->setRunning(ok);
  if (ok) {
    playbackTotal_ = 0;
    if (session_->recording()) recordClock_.start();
    emit liveChanged(true);
    dock_->raise();
    statusTick_.start();
    emit message(tr("Live (%1): looking for a face…").arg(session_->sourceName()), 3000);
  }
  updateStatusLine();
  return ok;
}

void LiveWorkspace::stop() {
  session_->stop();
  session_->stopPlayback();
  backToAuthoring(tr("Stopped."));
}

void LiveWorkspace::backToAuthoring(const QString& note) {
  statusTick_.stop();
  playbackTotal_ = 0;
  panel_->setRunning(session_->running());
  panel_->setRecording(false);
  session_->setRecording(false);
  panel_->sourceView()->clear(note);
  panel_->setReadout(QString());
  view_->showRest();
  view_->setAvatarTransform(Eigen::Affine3d::Identity());
  emit liveChanged(false);
  emit statsText(QString());
  updateStatusLine();
}

void LiveWorkspace::updateStatusLine() {
  const int frames = int(session_->take().frames.size());
  if (session_->playing() && playbackTotal_ > 0) {
    panel_->setStatus(tr("▶ Playing take: frame %1 of %2").arg(playbackShown_).arg(playbackTotal_), QColor(40, 140, 60));
  } else if (session_->recording()) {
    const qint64 ms = recordClock_.isValid() ? recordClock_.elapsed() : 0;
    panel_->setStatus(tr("● REC %1:%2 · %n frames", nullptr, frames)
                          .arg(ms / 60000)
                          .arg(QString::number((ms % 60000) / 1000.0, 'f', 1).rightJustified(4, '0')),
                      QColor(210, 30, 30));
  } else if (session_->running()) {
    const int loops = session_->fileLoops();
    panel_->setStatus(loops > 0 ? tr("Live: %1 · pass %2").arg(session_->sourceName()).arg(loops + 1)
                                : tr("Live: %1").arg(session_->sourceName()));
  } else {
    panel_->setStatus(frames > 0 ? tr("Take in memory: %n frames (Play Take, Save Take…)", nullptr, frames) : QString());
  }
}

void LiveWorkspace::onFrame(const std::shared_ptr<const ClonedFrame>& f) {
  if (session_->playing()) ++playbackShown_;
  if (!f->image.empty()) panel_->sourceView()->setFrame(f);
  if (f->positions.rows() > 0) view_->showDeformed(f->positions);
  view_->setAvatarTransform(f->avatarTransform);
  const EulerDeg e = f->pose.euler();
  panel_->setReadout(tr("Frame %1 · %2").arg(f->index).arg(QString::fromUtf8(toString(f->status))) + "\n" +
                     tr("yaw %1° pitch %2° roll %3° · t (%4, %5, %6) mm")
                         .arg(e.yaw, 0, 'f', 1)
                         .arg(e.pitch, 0, 'f', 1)
                         .arg(e.roll, 0, 'f', 1)
                         .arg(f->pose.translation.x(), 0, 'f', 0)
                         .arg(f->pose.translation.y(), 0, 'f', 0)
                         .arg(f->pose.translation.z(), 0, 'f', 0));
  if (session_->playing()) updateStatusLine();
}

QString LiveWorkspace::suggestedTakeName() {
  return QStringLiteral("take-%1.take.json").arg(QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss"));
}

QString LiveWorkspace::withTakeSuffix(const QString& path) {
  if (path.isEmpty() || path.endsWith(".take.json", Qt::CaseInsensitive)) return path;
  if (path.endsWith(".json", Qt::CaseInsensitive)) return path.chopped(5) + ".take.json";
  return path + ".take.json";
}

void LiveWorkspace::saveTake() {
  if (session_->take().empty()) {
    emit message(tr("Nothing recorded yet."), 3000);
    return;
  }
  const QString dir = studioFileFolder("takes");
  const QString path = withTakeSuffix(QFileDialog::getSaveFileName(window_, tr("Save Take"), dir + "/" + suggestedTakeName(),
                                                                   tr("Takes (*.take.json)")));
  if (path.isEmpty()) return;
  rememberStudioFileFolder("takes", path);
  try {
    writeTake(session_->take(), path);
    emit message(tr("Saved take %1").arg(QFileInfo(path).fileName()), 4000);
  } catch (const std::exception& e) {
    emit errorOccurred(QString::fromStdString(e.what()));
  }
}

void LiveWorkspace::loadTake() {
  const QString path = QFileDialog::getOpenFileName(window_, tr("Load Take"), studioFileFolder("takes"),
                                                    tr("Takes (*.take.json *.json)"));
  if (path.isEmpty()) return;
  rememberStudioFileFolder("takes", path);
  try {
    session_->setTake(readTake(path));
    emit message(tr("Loaded take %1 (%n frames)", nullptr, int(session_->take().frames.size())).arg(QFileInfo(path).fileName()), 4000);
    updateStatusLine();
  } catch (const std::exception& e) {
    emit errorOccurred(QString::fromStdString(e.what()));
  }
}

}  // namespace fc::ui
