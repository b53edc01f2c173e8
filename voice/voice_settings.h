#pragma once
// What the operator can set about the voice (the console keeps it in QSettings): language,
// espeak's rate, volume and pitch, mute, and the announcer's limits.

#include <QString>
#include <string>

class QSettings;

namespace handover::voice {

struct VoiceSettings {
  QString language = QStringLiteral("en");  ///< "en", "de" or "ru" (000's authors' languages).
  /// espeak-ng voice variant ("f3", "m2", "klatt", … in espeak-ng-data/voices/!v); empty: the
  /// language's default voice.
  QString variant;
  int rate_wpm = 165;  ///< espeak-ng words per minute, 80…450 (its normal is 175).
  int volume = 100;    ///< espeak-ng amplitude, 0…200 (100 normal).
  int pitch = 50;      ///< espeak-ng base pitch, 0…100 (50 normal).
  bool muted = false;  ///< Muted: nothing is synthesised or played.
  /// Normal announcements start at most one per this many seconds; over the limit only the
  /// newest waits (the hand wandering between zones must not make it chatter).
  double min_interval_s = 1.5;
  /// The same text again within this many seconds of the last time it was said is merged.
  double repeat_window_s = 5.0;
};

/// The espeak-ng voice for a language code: en→"en", de→"de", ru→"ru"; anything else "en".
const char* espeakVoiceFor(const QString& language);

/// The espeak-ng voice name for the settings: the language's voice, "+variant" if one is set.
std::string espeakVoiceName(const VoiceSettings& settings);

/// Reads the "voice/…" keys; missing or out-of-range values fall back to the defaults (a hand-
/// edited settings file must not make the voice mute or unintelligible).
VoiceSettings loadVoiceSettings(const QSettings& settings);
void saveVoiceSettings(const VoiceSettings& voice, QSettings& settings);

/// The languages the voice speaks, as codes.
inline constexpr const char* kLanguages[] = {"en", "de", "ru"};

}  // namespace handover::voice
