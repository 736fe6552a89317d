#include "ui/studio/rig_autosave.h"

#include "ui/studio/rig_document.h"

#include <QElapsedTimer>
#include <QSettings>
#include <QtConcurrent/QtConcurrentRun>

namespace fc::ui {

int RigAutosave::savedIntervalSeconds() {
  return std::max(0, QSettings().value("autosave/intervalSeconds", kDefaultIntervalSeconds).toInt());
}

void RigAutosave::saveIntervalSeconds(int seconds) { QSettings().setValue("autosave/intervalSeconds", std::max(0, seconds)); }

RigAutosave::RigAutosave(RigDocument* doc, QObject* parent)
    : QObject(parent), doc_(doc), intervalSeconds_(savedIntervalSeconds()) {
  timer_.setSingleShot(true);
  connect(&timer_, &QTimer::timeout, this, &RigAutosave::writeNow);
  connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &RigAutosave::onWriteFinished);
  connect(doc_->undoStack(), &QUndoStack::indexChanged, this, &RigAutosave::onDocumentChanged);
  connect(doc_->undoStack(), &QUndoStack::cleanChanged, this, [this](bool clean) {
    if (!clean) return onDocumentChanged();  // also a recovered rig (markModified)
    // Saved, undone back to the saved state, or replaced by another rig: the file on disk
    // (or nothing) is the document now. A write in flight is removed when it ends.
    timer_.stop();
    if (!isWriting()) session_.remove();
  });
}

RigAutosave::~RigAutosave() { watcher_.waitForFinished(); }

void RigAutosave::setIntervalSeconds(int seconds) {
  intervalSeconds_ = std::max(0, seconds);
  timer_.stop();
  onDocumentChanged();
}

void RigAutosave::onDocumentChanged() {
  if (finished_ || intervalSeconds_ <= 0 || !doc_->isModified() || timer_.isActive()) return;
  timer_.start(intervalSeconds_ * 1000);
}

void RigAutosave::writeNow() {
  if (finished_ || !doc_->hasAvatar() || !doc_->isModified()) return;
  if (isWriting()) {  // a slow disk: try again after another interval
    onDocumentChanged();
    return;
  }
  QElapsedTimer gui;
  gui.start();
  const Rig rig = doc_->rig();  // a snapshot: the GUI thread may edit on while it is written
  const QString rigPath = doc_->rigPath();
  const AutosaveSession* session = &session_;  // outlives the job: the destructor waits
  watcher_.setFuture(QtConcurrent::run([rig, rigPath, session] {
    QElapsedTimer t;
    t.start();
    Outcome o;
    o.ok = session->write(rig, rigPath, &o.error);
    o.ms = t.nsecsElapsed() / 1e6;
    return o;
  }));
  lastSnapshotMs_ = gui.nsecsElapsed() / 1e6;
}

void RigAutosave::onWriteFinished() {
  const Outcome o = watcher_.result();
  lastWriteMs_ = o.ms;
  if (finished_ || !doc_->isModified()) {
    session_.remove();  // saved or closed while writing: the autosave is already stale
    return;
  }
  if (o.ok) emit written(session_.rigFile(), o.ms);
  else emit failed(tr("Autosave failed: %1").arg(o.error));
  // Edits made during the write have started the next interval already; none: nothing to do.
}

void RigAutosave::finish() {
  finished_ = true;
  timer_.stop();
  watcher_.waitForFinished();
  session_.remove();
}

void RigAutosave::adopt(const RecoverableRig& r) {
  if (!session_.adopt(r)) emit failed(tr("The recovered autosave could not be moved to this session; it is kept in %1.").arg(r.rigFile));
  onDocumentChanged();
}

}  // namespace fc::ui
