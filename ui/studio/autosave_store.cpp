#include "ui/studio/autosave_store.h"

#include "core/rig/rig_io.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QSaveFile>
#include <QStandardPaths>
#include <QUuid>

#include <algorithm>
#include <filesystem>

namespace fc::ui {
namespace {

QString lockPath(const QString& folder, const QString& id) { return folder + "/" + id + ".lock"; }
QString rigPath(const QString& folder, const QString& id) { return folder + "/" + id + ".rig.json"; }
QString infoPath(const QString& folder, const QString& id) { return folder + "/" + id + ".info.json"; }

bool saveAtomically(const QString& path, const QByteArray& bytes, QString* error) {
  // QSaveFile, not core's writeFileAtomically: see file_backup.cpp.
  QSaveFile f(path);
  if (f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size() && f.commit()) return true;
  if (error) *error = f.errorString();
  return false;
}

// Renames that replace the target (QFile::rename refuses an existing one).
bool replaceFile(const QString& from, const QString& to) {
  std::error_code ec;
  std::filesystem::rename(from.toStdString(), to.toStdString(), ec);
  return !ec;
}

}  // namespace

QString autosaveFolder() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + "/autosave";
  QDir().mkpath(dir);
  return dir;
}

QList<RecoverableRig> findRecoverableRigs(const QString& folder) {
  QList<RecoverableRig> found;
  const QDir dir(folder);
  for (const QFileInfo& lockInfo : dir.entryInfoList({"*.lock"}, QDir::Files)) {
    const QString id = lockInfo.completeBaseName();
    auto lock = std::make_shared<QLockFile>(lockInfo.absoluteFilePath());
    lock->setStaleLockTime(0);  // only a dead owner makes a lock stale, never its age
    if (!lock->tryLock(0)) continue;  // a running studio owns it
    if (!QFileInfo::exists(rigPath(folder, id))) continue;  // crashed before any autosave: lock goes
    RecoverableRig r;
    r.id = id;
    r.rigFile = rigPath(folder, id);
    r.savedAt = QFileInfo(r.rigFile).lastModified();
    QFile info(infoPath(folder, id));
    if (info.open(QIODevice::ReadOnly)) {
      const QJsonObject o = QJsonDocument::fromJson(info.readAll()).object();
      r.originalRigPath = o.value("rigPath").toString();
      r.meshPath = o.value("meshPath").toString();
    }
    r.claim = lock;
    found << r;
  }
  // A session that crashed before writing its lock (or whose lock was deleted) still counts.
  for (const QFileInfo& rigInfo : dir.entryInfoList({"*.rig.json"}, QDir::Files)) {
    const QString id = rigInfo.fileName().chopped(int(qstrlen(".rig.json")));
    if (QFileInfo::exists(lockPath(folder, id))) continue;
    auto lock = std::make_shared<QLockFile>(lockPath(folder, id));
    lock->setStaleLockTime(0);
    if (!lock->tryLock(0)) continue;
    RecoverableRig r;
    r.id = id;
    r.rigFile = rigInfo.absoluteFilePath();
    r.savedAt = rigInfo.lastModified();
    r.claim = lock;
    found << r;
  }
  std::sort(found.begin(), found.end(), [](const RecoverableRig& a, const RecoverableRig& b) { return a.savedAt > b.savedAt; });
  return found;
}

void discardRecoverable(RecoverableRig& r) {
  const QString folder = QFileInfo(r.rigFile).absolutePath();
  QFile::remove(r.rigFile);
  QFile::remove(infoPath(folder, r.id));
  if (r.claim) r.claim->unlock();  // deletes the lock file
  r.claim.reset();
}

AutosaveSession::AutosaveSession(const QString& folder)
    : folder_(folder), id_(QUuid::createUuid().toString(QUuid::WithoutBraces)) {
  lock_ = std::make_unique<QLockFile>(lockPath(folder_, id_));
  lock_->setStaleLockTime(0);
  lock_->tryLock(0);  // a fresh random name: only fails when the folder is not writable
}

AutosaveSession::~AutosaveSession() = default;  // QLockFile's destructor unlocks and deletes

QString AutosaveSession::rigFile() const { return rigPath(folder_, id_); }
QString AutosaveSession::infoFile() const { return infoPath(folder_, id_); }
bool AutosaveSession::hasLock() const { return lock_ && lock_->isLocked(); }

bool AutosaveSession::write(const Rig& rig, const QString& originalRigPath, QString* error) const {
  // The rig first: an info file without a rig is ignored, a rig without info still recovers.
  const std::string text = rigToText(rig);
  if (!saveAtomically(rigFile(), QByteArray::fromRawData(text.data(), qsizetype(text.size())), error)) return false;
  QJsonObject info;
  info["rigPath"] = originalRigPath;
  info["meshPath"] = QString::fromStdString(rig.mesh.path);
  info["savedAt"] = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
  return saveAtomically(infoFile(), QJsonDocument(info).toJson(), error);
}

void AutosaveSession::remove() const {
  QFile::remove(rigFile());
  QFile::remove(infoFile());
}

bool AutosaveSession::adopt(const RecoverableRig& r) const {
  const QString folder = QFileInfo(r.rigFile).absolutePath();
  if (!replaceFile(r.rigFile, rigFile())) return false;
  replaceFile(infoPath(folder, r.id), infoFile());  // optional file
  if (r.claim) r.claim->unlock();
  return true;
}

}  // namespace fc::ui
