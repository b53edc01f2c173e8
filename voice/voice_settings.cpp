#include "voice/voice_settings.h"

namespace handover::voice {

const char* espeakVoiceFor(const QString& language) {
  const QString code = language.left(2).toLower();  // "de_DE" → "de"
  for (const char* l : kLanguages)
    if (code == QLatin1String(l))
      return l;
  return "en";
}

std::string espeakVoiceName(const VoiceSettings& settings) {
  std::string name = espeakVoiceFor(settings.language);
  if (!settings.variant.isEmpty())
    name += "+" + settings.variant.toStdString();
  return name;
}

}  // namespace handover::voice
