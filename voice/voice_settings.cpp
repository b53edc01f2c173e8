#include "voice/voice_settings.h"

#include <QSettings>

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

VoiceSettings loadVoiceSettings(const QSettings& settings) {
  const VoiceSettings defaults;
  VoiceSettings v;
  const QString language = settings.value("language", defaults.language).toString();
  v.language = defaults.language;
  for (const char* code : kLanguages)
    if (language == QLatin1String(code))
      v.language = language;
  v.variant = settings.value("voice/variant", defaults.variant).toString();
  const auto ranged = [&](const char* key, int fallback, int lo, int hi) {
    bool ok = false;
    const int x = settings.value(key, fallback).toInt(&ok);
    return ok && x >= lo && x <= hi ? x : fallback;
  };
  v.rate_wpm = ranged("voice/rate_wpm", defaults.rate_wpm, 80, 450);
  v.volume = ranged("voice/volume", defaults.volume, 0, 200);
  v.pitch = ranged("voice/pitch", defaults.pitch, 0, 100);
  v.muted = settings.value("voice/muted", defaults.muted).toBool();
  return v;
}

void saveVoiceSettings(const VoiceSettings& v, QSettings& settings) {
  settings.setValue("language", v.language);
  settings.setValue("voice/variant", v.variant);
  settings.setValue("voice/rate_wpm", v.rate_wpm);
  settings.setValue("voice/volume", v.volume);
  settings.setValue("voice/pitch", v.pitch);
  settings.setValue("voice/muted", v.muted);
}

}  // namespace handover::voice
