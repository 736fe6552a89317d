#pragma once
// Where autosaves live and who owns them. Every running studio is one *session* with a
// random id and three files in <AppLocalDataLocation>/autosave/:
//   <id>.lock      QLockFile, held for the session's lifetime (removed on exit; a crash leaves
//                  it behind with a dead PID, which is how a later launch tells a crash)
//   <id>.rig.json  the open rig, same format as a saved rig (core/rig/rig_io), written atomically
//   <id>.info.json where the rig came from (its file, if any) and when it was autosaved
// A rig file whose lock nobody holds is *recoverable*: its session ended without removing it.
#include "core/rig/rig.h"

#include <QDateTime>
#include <QList>
#include <QString>

#include <memory>

class QLockFile;

namespace fc::ui {

// The folder; created on first use. Tests point XDG_DATA_HOME elsewhere to isolate it.
QString autosaveFolder();

// One autosave left behind by a session that did not end cleanly. While this object (or a
// copy) lives, its lock is held by us, so a second studio started at the same time does not
// offer it too.
struct RecoverableRig {
  QString id;
  QString rigFile;          // the autosaved rig
  QString originalRigPath;  // the file the user was editing; empty for a never-saved rig
  QString meshPath;         // the avatar (absolute), for the dialog
  QDateTime savedAt;
  std::shared_ptr<QLockFile> claim;
};

// Recoverable autosaves in `folder`, newest first. Stale locks without a rig are cleared.
QList<RecoverableRig> findRecoverableRigs(const QString& folder = autosaveFolder());
// Delete a recoverable autosave (the user chose Discard); releases the claim.
void discardRecoverable(RecoverableRig& r);

// This process's slot. write() touches no member state: it may run on a worker thread while
// the GUI thread keeps the object.
class AutosaveSession {
 public:
  explicit AutosaveSession(const QString& folder = autosaveFolder());
  ~AutosaveSession();  // releases the lock; the rig file stays unless remove() was called
  AutosaveSession(const AutosaveSession&) = delete;
  AutosaveSession& operator=(const AutosaveSession&) = delete;

  QString id() const { return id_; }
  QString rigFile() const;
  QString infoFile() const;
  bool hasLock() const;

  // Atomic (QSaveFile): a crash mid-write keeps the previous autosave. False + *error on failure.
  bool write(const Rig& rig, const QString& originalRigPath, QString* error) const;
  void remove() const;                        // rig + info (clean save, close or discard)
  bool adopt(const RecoverableRig& r) const;  // move a recovered autosave into this session

 private:
  QString folder_;
  QString id_;
  std::unique_ptr<QLockFile> lock_;
};

}  // namespace fc::ui
