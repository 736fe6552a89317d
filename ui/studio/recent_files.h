#pragma once
// The File ▸ Open Recent list, kept in QSettings (most recent first, existing files only).
#include <QStringList>

namespace fc::ui {

class RecentFiles {
 public:
  static constexpr int kMax = 8;
  QStringList list() const;      // existing files only
  void add(const QString& path);  // moves to the front
  void clear();
};

}  // namespace fc::ui
