#include "ui/studio/take.h"

#include <QFile>
#include <QSaveFile>

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace fc::ui {

TakeFrame takeFrameFrom(const ClonedFrame& f) {
  TakeFrame t;
  t.timeSec = f.timeSec;
  t.status = toString(f.trackStatus);
  t.pose = f.pose;
  t.avatarTransform = f.avatarTransform;
  t.displacements = f.avatarDisplacements;
  t.dv = f.dv;
  return t;
}

void writeTake(const Take& take, const QString& path) {
  const std::string text = takeToText(take);
  // Atomic (the old take survives a failed write); QSaveFile, not core's helper: see file_backup.cpp.
  QSaveFile out(path);
  if (!out.open(QIODevice::WriteOnly)) throw std::runtime_error(path.toStdString() + ": " + out.errorString().toStdString());
  out.write(text.data(), qint64(text.size()));
  if (!out.commit()) throw std::runtime_error(path.toStdString() + ": " + out.errorString().toStdString());
}

Take readTake(const QString& path) {
  QFile in(path);
  if (!in.open(QIODevice::ReadOnly)) throw std::runtime_error(path.toStdString() + ": " + in.errorString().toStdString());
  const QByteArray bytes = in.readAll();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(bytes.constData(), bytes.constData() + bytes.size());
  } catch (const std::exception& e) {
    throw std::runtime_error(path.toStdString() + ": not JSON (" + e.what() + ")");
  }
  try {
    return takeFromJson(j);
  } catch (const std::exception& e) {
    throw std::runtime_error(path.toStdString() + ": " + e.what());
  }
}

}  // namespace fc::ui
