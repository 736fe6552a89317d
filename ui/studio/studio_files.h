#pragma once
// Where the studio's Save and Export dialogs open and what name they suggest. Never the
// installed resources folder (a built-in avatar's folder is not the artist's, and may be
// read-only): the folder last used for that kind of file, else the user's Documents.
#include <QString>

namespace fc::ui {

// `kind`: "rigs", "configurations", "takes". An existing folder, absolute.
QString studioFileFolder(const QString& kind);
void rememberStudioFileFolder(const QString& kind, const QString& chosenFile);
// True for files under resourceDir() (the built-in avatars).
bool isBuiltinResource(const QString& path);
// "<folder>/<avatar stem><suffix>": the avatar's own folder when it is the user's and
// writable, else studioFileFolder(kind). `suffix` e.g. ".rig.json".
QString suggestedFileFor(const QString& avatarPath, const QString& kind, const QString& suffix);

}  // namespace fc::ui
