#pragma once
// RigAutosave: keeps a copy of the modified rig in this session's autosave slot
// (autosave_store.h), so a crash loses at most one interval of work. The first change after
// a save (or after the last autosave) starts a single-shot timer of intervalSeconds(); further
// edits do not push it back, so a user who never stops editing is still saved. The rig is
// copied on the GUI thread (cheap: labels are shared) and written on a worker thread, so a
// multi-million-vertex rig (tens of MB of JSON) never stalls the event loop.
#include "ui/studio/autosave_store.h"

#include <QFutureWatcher>
#include <QObject>
#include <QTimer>

namespace fc::ui {

class RigDocument;

class RigAutosave : public QObject {
  Q_OBJECT
 public:
  static constexpr int kDefaultIntervalSeconds = 30;
  // Settings ▸ Autosave, remembered in QSettings ("autosave/intervalSeconds"; 0 = off).
  static int savedIntervalSeconds();
  static void saveIntervalSeconds(int seconds);

  RigAutosave(RigDocument* doc, QObject* parent = nullptr);
  ~RigAutosave() override;

  int intervalSeconds() const { return intervalSeconds_; }
  void setIntervalSeconds(int seconds);  // this session only; 0 stops autosaving
  const AutosaveSession& session() const { return session_; }
  bool isWriting() const { return watcher_.isRunning(); }
  double lastWriteMs() const { return lastWriteMs_; }  // JSON + write, on the worker
  double lastSnapshotMs() const { return lastSnapshotMs_; }  // the GUI thread's share: copy the rig, start the job

  // The document is saved, discarded or closed cleanly: no autosave may outlive it.
  // Waits for a write in flight (the window is closing), then removes the files.
  void finish();
  // A recovered autosave becomes this session's (kept until the rig is saved or discarded).
  void adopt(const RecoverableRig& r);
  void writeNow();  // what the timer does

 signals:
  void written(const QString& file, double ms);
  void failed(const QString& message);

 private:
  struct Outcome {
    bool ok = false;
    QString error;
    double ms = 0;
  };
  void onDocumentChanged();
  void onWriteFinished();

  RigDocument* doc_;
  AutosaveSession session_;
  QTimer timer_;
  QFutureWatcher<Outcome> watcher_;
  int intervalSeconds_ = kDefaultIntervalSeconds;
  double lastWriteMs_ = 0;
  double lastSnapshotMs_ = 0;
  bool finished_ = false;
};

}  // namespace fc::ui
