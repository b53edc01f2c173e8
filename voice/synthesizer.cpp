#include "voice/synthesizer.h"

#include <espeak-ng/speak_lib.h>

#include <QByteArray>
#include <algorithm>

namespace handover::voice {
namespace {

/// The utterance being synthesised: set while Synthesizer's mutex is held, so one at a time.
/// (espeak's user_data does not reach every callback: chunks without events carry none.)
struct Job {
  const Synthesizer::ChunkFn* chunk = nullptr;
  bool stopped = false;
};
Job* g_job = nullptr;

// espeak-ng calls this synchronously from espeak_Synth with each chunk; the last call has
// samples == nullptr. Returning 1 aborts the utterance.
int onSamples(short* samples, int count, espeak_EVENT*) {
  Job* job = g_job;
  if (!job || job->stopped)
    return 1;
  if (samples && count > 0 && !(*job->chunk)(samples, count)) {
    job->stopped = true;
    return 1;
  }
  return 0;
}

// espeak's buffer: how much audio each callback carries. Small, so the first samples come
// early; the callback's cost is negligible beside synthesis.
constexpr int kBufferMs = 20;

}  // namespace

Synthesizer& Synthesizer::instance() {
  // espeak-ng's state is global; so is its one owner (the exception to "no globals").
  static Synthesizer synthesizer;
  return synthesizer;
}

Synthesizer::Synthesizer() {
  const int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, kBufferMs, nullptr, 0);
  if (rate <= 0) {
    error_ = QStringLiteral("espeak-ng could not be initialised (are its data files installed?)");
    return;
  }
  sample_rate_ = rate;
  espeak_SetSynthCallback(&onSamples);
}

Synthesizer::~Synthesizer() {
  if (sample_rate_ > 0)
    espeak_Terminate();
}

QString Synthesizer::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

bool Synthesizer::applyLocked(const SynthesisParams& params) {
  if (params.voice != voice_) {
    if (espeak_SetVoiceByName(params.voice.c_str()) != EE_OK) {
      error_ =
          QStringLiteral("espeak-ng has no voice '%1'").arg(QString::fromStdString(params.voice));
      voice_.clear();
      return false;
    }
    voice_ = params.voice;
  }
  espeak_SetParameter(espeakRATE,
                      std::clamp(params.rate_wpm, espeakRATE_MINIMUM, espeakRATE_MAXIMUM), 0);
  espeak_SetParameter(espeakVOLUME, std::clamp(params.volume, 0, 200), 0);
  espeak_SetParameter(espeakPITCH, std::clamp(params.pitch, 0, 100), 0);
  return true;
}

bool Synthesizer::synthesize(const QString& text, const SynthesisParams& params,
                             const ChunkFn& chunk) {
  std::lock_guard lock(mutex_);
  if (sample_rate_ <= 0)
    return false;
  if (!applyLocked(params))
    return false;
  const QByteArray utf8 = text.toUtf8();
  Job job{&chunk, false};
  g_job = &job;
  const espeak_ERROR e = espeak_Synth(utf8.constData(), std::size_t(utf8.size()) + 1, 0,
                                      POS_CHARACTER, 0, espeakCHARS_UTF8, nullptr, nullptr);
  g_job = nullptr;
  if (e != EE_OK) {
    error_ = QStringLiteral("espeak-ng could not synthesise (error %1)").arg(int(e));
    return false;
  }
  return true;
}

Pcm Synthesizer::synthesize(const QString& text, const SynthesisParams& params) {
  Pcm pcm;
  pcm.sample_rate = sample_rate_;
  synthesize(text, params, [&](const qint16* s, int n) {
    pcm.samples.insert(pcm.samples.end(), s, s + n);
    return true;
  });
  return pcm;
}

}  // namespace handover::voice
