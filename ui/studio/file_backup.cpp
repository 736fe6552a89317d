#include "ui/studio/file_backup.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

namespace fc::ui {

QString backupPathFor(const QString& path) { return path + QStringLiteral(".bak"); }

bool backupExistingFile(const QString& path, QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (!QFileInfo(path).isFile()) return true;  // first save: nothing to keep
  QFile in(path);
  if (!in.open(QIODevice::ReadOnly))
    return fail(QCoreApplication::translate("fc::ui::FileBackup", "cannot read the previous file (%1)").arg(in.errorString()));
  // QSaveFile rather than core's writeFileAtomically (core/mesh/atomic_file.h): it is Qt's own
  // well-kept atomic save (temporary in the same folder, fsync in commit(), rename, the target's
  // permissions kept, Qt's error strings) and the studio writes through Qt. It does not sync the
  // folder after the rename: a power loss right after may bring back the previous version of the
  // file, never an empty or torn one.
  QSaveFile out(backupPathFor(path));
  if (!out.open(QIODevice::WriteOnly))
    return fail(QCoreApplication::translate("fc::ui::FileBackup", "cannot write the backup %1 (%2)")
                    .arg(QFileInfo(out.fileName()).fileName(), out.errorString()));
  // Chunks: rigs of multi-million-vertex meshes are tens of MB.
  char buf[1 << 16];
  for (qint64 n; (n = in.read(buf, sizeof buf)) > 0;)
    if (out.write(buf, n) != n) break;
  if (in.error() != QFileDevice::NoError || !out.commit())
    return fail(QCoreApplication::translate("fc::ui::FileBackup", "cannot write the backup %1 (%2)")
                    .arg(QFileInfo(out.fileName()).fileName(), out.errorString()));
  return true;
}

}  // namespace fc::ui
