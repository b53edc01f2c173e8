#pragma once
// The robot's voice (000 §3: it "will announce the current phase (what it is going to do), the
// status of the operation or whether some errors have occurred"): fed the engine's events, it
// says their announcements in the chosen language. The console and the runner use it.
//
// Pipeline: EngineEvent (Announcement, English source string) → Announcer (priorities,
// merging, rate limit) → QCoreApplication::translate("Announcement", …) → espeak-ng on the
// voice's own thread, chunk by chunk → AudioOutput (QAudioSink, or nowhere without a device).
// Lives on the thread that creates it (the GUI thread); synthesis never runs there.

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QThread>
#include <QTimer>
#include <atomic>
#include <memory>

#include "engine/task/engine_events.h"
#include "voice/announcer.h"
#include "voice/audio_output.h"
#include "voice/synthesizer.h"
#include "voice/voice_settings.h"

namespace handover::voice {

class Voice : public QObject {
  Q_OBJECT
 public:
  explicit Voice(VoiceSettings settings = {}, QObject* parent = nullptr);
  ~Voice() override;

  const VoiceSettings& settings() const { return settings_; }
  void setSettings(const VoiceSettings& settings);
  /// "en", "de" or "ru": the espeak voice for the language (the application installs the
  /// translators). Takes effect with the next utterance.
  void setLanguage(const QString& code);
  /// Muted: what is being said stops, nothing more is synthesised or played.
  void setMuted(bool muted);

  bool hasAudioDevice() const { return output_.hasDevice(); }
  /// Without a device, whether an utterance lasts as long as it would sound (default: yes).
  void setPaceWithoutDevice(bool pace) { output_.setPaceWithoutDevice(pace); }
  bool speaking() const { return announcer_.current().has_value(); }
  /// Samples synthesised so far (all utterances).
  qint64 samplesSynthesized() const { return samples_synthesized_; }

 public slots:
  /// Says the event's announcement (kind Announcement); other kinds are ignored.
  void onEngineEvent(const handover::task::EngineEvent& event);
  void onEngineEvents(const handover::task::EventQueue& events);
  /// Says an announcement by its English source string (context "Announcement").
  void say(const QString& source_text, bool urgent = false);
  /// Silences the voice and forgets what waits.
  void stop();

 signals:
  /// The translated text the robot starts to say now (the console shows it).
  void utteranceStarted(const QString& text, bool urgent);
  /// Its first samples are synthesised (playback can begin).
  void firstSamplesReady(const QString& text);
  /// It has been said to the end.
  void utteranceFinished(const QString& text);
  /// It was cut off by an error (or stop, mute).
  void utteranceInterrupted(const QString& text);

 private:
  double nowS() const { return clock_.nsecsElapsed() * 1e-9; }
  void pump();
  void begin(const Utterance& u);
  void onChunk(std::uint64_t id, const QByteArray& pcm);
  void onSynthesized(std::uint64_t id, bool ok);
  void onDrained();
  void cutOff();
  SynthesisParams params() const;

  VoiceSettings settings_;
  Announcer announcer_;
  AudioOutput output_;
  QElapsedTimer clock_;
  QTimer due_;    ///< Wakes the announcer when a rate-limited announcement is due.
  QString text_;  ///< What is being said, translated.
  bool first_chunk_ = false;
  qint64 samples_synthesized_ = 0;
  bool warned_synthesis_ = false;
  /// The utterance synthesis is for; anything else stops (0: none).
  std::shared_ptr<std::atomic<std::uint64_t>> live_id_;
  QThread thread_;
  QObject* worker_ = nullptr;  ///< Context object on thread_; deleted when it finishes.
};

}  // namespace handover::voice
