#include "ui/studio/language.h"

#include <QCoreApplication>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace fc::ui {
namespace {
constexpr auto kKey = "ui/language";

QTranslator*& currentTranslator() {
  static QTranslator* t = nullptr;
  return t;
}
}  // namespace

QList<LanguageChoice> availableLanguages() {
  return {{QString(), QCoreApplication::translate("fc::ui::Language", "System default")},
          {QStringLiteral("en"), QStringLiteral("English")},
          {QStringLiteral("ko"), QStringLiteral("한국어")}};
}

QString savedLanguage() { return QSettings().value(kKey).toString(); }

void saveLanguage(const QString& code) { QSettings().setValue(kKey, code); }

QString applyLanguage(const QString& code) {
  if (QTranslator* old = currentTranslator()) {
    QCoreApplication::removeTranslator(old);
    delete old;
    currentTranslator() = nullptr;
  }
  const QLocale locale = code.isEmpty() ? QLocale::system() : QLocale(code);
  auto* t = new QTranslator(QCoreApplication::instance());
  // English is the source language: no translator needed, but loading fails harmlessly.
  if (t->load(locale, QStringLiteral("facecloner"), QStringLiteral("_"), QStringLiteral(":/i18n"))) {
    QCoreApplication::installTranslator(t);
    currentTranslator() = t;
    return t->language();
  }
  delete t;
  return QStringLiteral("en");
}

}  // namespace fc::ui
