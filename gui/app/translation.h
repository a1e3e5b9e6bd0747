#pragma once
// The window's languages: the embedded .qm files (:/i18n/visgrasp_LANG.qm) and the choice made in
// the settings ("language": system, en, zh_TW) or, on first start, by the system locale.
#include <QString>
#include <QTranslator>

namespace visgrasp::app {

// "zh_TW", "en": the language to use for a setting ("system" or empty: from `system_locale`).
QString chooseLanguage(const QString& setting, const QString& system_locale);
// Loads the embedded translation of `language` into `translator` ("en" loads nothing and
// returns true: the sources are English). False when there is no such translation.
bool loadTranslation(QTranslator& translator, const QString& language);
// Loads Qt's own translation of its strings (OK, Cancel, the file dialog: qtbase_LANG.qm from
// Qt's translations folder; Debian: qt6-translations-l10n). "en" loads nothing, returns true.
bool loadQtTranslation(QTranslator& translator, const QString& language);

}  // namespace visgrasp::app
