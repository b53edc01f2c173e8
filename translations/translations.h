#pragma once
// Where the shipped translations are: compiled into every binary that links
// handover_translations, as Qt resources :/i18n/handover_<lang>.qm (qt_add_translations).

#include <QString>
#include <QStringList>

namespace handover::i18n {

/// The languages with a shipped translation (English is the source language and has none).
QStringList shippedLanguages();

/// The resource path of a language's compiled translation, e.g. ":/i18n/handover_de.qm".
QString translationResource(const QString& language);

}  // namespace handover::i18n
