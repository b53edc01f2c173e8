#include "translations/translations.h"

namespace handover::i18n {

QStringList shippedLanguages() {
  return {QStringLiteral("de"), QStringLiteral("ru")};
}

QString translationResource(const QString& language) {
  return QStringLiteral(":/i18n/handover_%1.qm").arg(language);
}

}  // namespace handover::i18n
