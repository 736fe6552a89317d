#pragma once
// UI language: follows the system locale unless the user picked one (Settings ▸ Language).
// Translations are compiled from translations/*.ts by lrelease and embedded as :/i18n/*.qm.
#include <QString>
#include <QStringList>

class QCoreApplication;

namespace fc::ui {

struct LanguageChoice {
  QString code;   // "" = follow the system, else "en", "ko", ...
  QString name;   // shown in the menu, in its own language
};

QList<LanguageChoice> availableLanguages();
QString savedLanguage();               // from QSettings ("" if never chosen)
void saveLanguage(const QString& code);
// Install the translator for `code` ("" = system locale). Returns the language applied.
QString applyLanguage(const QString& code);

}  // namespace fc::ui
