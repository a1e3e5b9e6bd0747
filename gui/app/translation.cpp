#include "app/translation.h"

#include <QLibraryInfo>

namespace visgrasp::app {

QString chooseLanguage(const QString& setting, const QString& system_locale) {
  if (!setting.isEmpty() && setting != QStringLiteral("system")) return setting;
  // Traditional Chinese for Taiwan, Hong Kong, Macau and any zh_Hant locale; English otherwise.
  const QString l = system_locale;
  if (l.startsWith("zh") &&
      (l.contains("TW") || l.contains("HK") || l.contains("MO") || l.contains("Hant")))
    return QStringLiteral("zh_TW");
  return QStringLiteral("en");
}

bool loadTranslation(QTranslator& translator, const QString& language) {
  if (language == QStringLiteral("en")) return true;
  return translator.load(QStringLiteral(":/i18n/visgrasp_%1.qm").arg(language));
}

bool loadQtTranslation(QTranslator& translator, const QString& language) {
  if (language == QStringLiteral("en")) return true;
  return translator.load(QStringLiteral("qtbase_%1").arg(language),
                         QLibraryInfo::path(QLibraryInfo::TranslationsPath));
}

}  // namespace visgrasp::app
