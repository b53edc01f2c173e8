#pragma once
// Text to 16-bit PCM with libespeak-ng. espeak-ng keeps global state (one voice, one set of
// parameters per process), so there is one Synthesizer per process, behind a mutex: callers on
// several threads take turns. The voice uses it from its one synthesis thread.
//
// Synthesis is chunked: espeak hands on samples as it makes them (every ~20 ms of audio), so
// playback can start before the utterance is done (the bench measures event → first sample).

#include <QString>
#include <functional>
#include <mutex>
#include <string>

#include "voice/pcm.h"

namespace handover::voice {

struct SynthesisParams {
  std::string voice = "en";  ///< espeak-ng voice name (espeakVoiceFor).
  int rate_wpm = 165;
  int volume = 100;
  int pitch = 50;
};

class Synthesizer {
 public:
  /// Samples as they are made; return false to stop the utterance (an error preempts it).
  using ChunkFn = std::function<bool(const qint16* samples, int count)>;

  /// The process's synthesiser; espeak-ng is initialised on first use.
  static Synthesizer& instance();

  Synthesizer(const Synthesizer&) = delete;
  Synthesizer& operator=(const Synthesizer&) = delete;

  /// False when espeak-ng could not start (no data files): then every synthesis fails.
  bool available() const { return sample_rate_ > 0; }
  int sampleRate() const { return sample_rate_; }

  /// Synthesises text (UTF-8), blocking until it is done or chunk returned false. False on an
  /// espeak error (unknown voice, not available); error() says which.
  bool synthesize(const QString& text, const SynthesisParams& params, const ChunkFn& chunk);
  /// The whole utterance at once (the WAV writer, tests).
  Pcm synthesize(const QString& text, const SynthesisParams& params);

  QString error() const;

 private:
  Synthesizer();
  ~Synthesizer();
  bool applyLocked(const SynthesisParams& params);

  mutable std::mutex mutex_;
  int sample_rate_ = 0;
  std::string voice_;  ///< The voice espeak has loaded (loading one reads its dictionary).
  QString error_;
};

}  // namespace handover::voice
