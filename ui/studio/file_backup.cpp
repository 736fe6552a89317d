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
