#include "ui/studio/studio_files.h"

#include "core/mesh/builtin_avatars.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>

namespace fc::ui {

QString studioFileFolder(const QString& kind) {
  const QString last = QSettings().value("files/last_" + kind + "_dir").toString();
  if (!last.isEmpty() && QFileInfo(last).isDir()) return last;
  const QString docs = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  if (!docs.isEmpty() && QFileInfo(docs).isDir()) return docs;
  return QDir::homePath();
}

void rememberStudioFileFolder(const QString& kind, const QString& chosenFile) {
  if (chosenFile.isEmpty()) return;
  QSettings().setValue("files/last_" + kind + "_dir", QFileInfo(chosenFile).absolutePath());
}

bool isBuiltinResource(const QString& path) {
  const QString res = QFileInfo(QString::fromStdString(resourceDir().string())).canonicalFilePath();
  const QString p = QFileInfo(path).canonicalFilePath();
  return !res.isEmpty() && !p.isEmpty() && (p == res || p.startsWith(res + "/"));
}

QString suggestedFileFor(const QString& avatarPath, const QString& kind, const QString& suffix) {
  const QFileInfo mesh(avatarPath);
  const QString stem = mesh.fileName().isEmpty() ? QStringLiteral("avatar") : mesh.completeBaseName();
  const bool own = !avatarPath.isEmpty() && !isBuiltinResource(avatarPath) && QFileInfo(mesh.absolutePath()).isWritable();
  const QString last = QSettings().value("files/last_" + kind + "_dir").toString();
  const QString folder = !last.isEmpty() && QFileInfo(last).isDir() ? last : own ? mesh.absolutePath() : studioFileFolder(kind);
  return QDir(folder).filePath(stem + suffix);
}

}  // namespace fc::ui
