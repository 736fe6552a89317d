#pragma once
// The backup of a file about to be overwritten: "name.rig.json" is copied to
// "name.rig.json.bak" before a save replaces it, so one bad save (wrong rig, a slip of the
// brush) never loses the previous version. The copy itself is atomic (QSaveFile): a crash
// while backing up leaves the old backup, never half of one.
#include <QString>

namespace fc::ui {

// "<path>.bak": beside the file, outside the "*.json" filter of the open dialogs.
QString backupPathFor(const QString& path);

// Copy `path` to backupPathFor(path) if `path` exists (nothing to do otherwise: true).
// On failure returns false with a message for people in *error; the backup is unchanged.
bool backupExistingFile(const QString& path, QString* error);

}  // namespace fc::ui
