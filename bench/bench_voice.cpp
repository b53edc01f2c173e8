// The voice's latency and speed: time from an engine event handed to Voice to the first
// synthesised sample back on the voice's (GUI) thread — idle, and an error preempting a phase
// announcement that is being said — median and p95 over 30 events (budget: ≤ 50 ms median,
// issue 6); and the real-time factor of espeak-ng synthesis (synthesis time / audio duration)
// over every announcement, per language.
//
// Run: QT_QPA_PLATFORM=offscreen build/bin/bench_voice

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "engine/task/announcements.h"
#include "voice/synthesizer.h"
#include "voice/voice.h"
#include "voice/voice_settings.h"

using namespace handover;

namespace {

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5));
  return v[i];
}

task::EngineEvent announcement(const char* text, bool urgent) {
  task::EngineEvent e;
  e.kind = task::EngineEvent::Kind::Announcement;
  e.text = text;
  e.priority = urgent ? task::EngineEvent::Priority::Urgent : task::EngineEvent::Priority::Normal;
  return e;
}

/// Hands one event to the voice and waits for its first samples; ms, or −1 on a time-out.
double eventToFirstSampleMs(voice::Voice& v, const task::EngineEvent& e) {
  QEventLoop loop;
  QTimer guard;
  guard.setSingleShot(true);
  QObject::connect(&guard, &QTimer::timeout, &loop, [&] { loop.exit(1); });
  const auto c = QObject::connect(&v, &voice::Voice::firstSamplesReady, &loop,
                                  [&](const QString&) { loop.exit(0); });
  QElapsedTimer t;
  guard.start(5000);
  t.start();
  v.onEngineEvent(e);
  const int rc = loop.exec();
  const double ms = t.nsecsElapsed() * 1e-6;
  QObject::disconnect(c);
  return rc == 0 ? ms : -1.0;
}

void report(const char* what, const std::vector<double>& ms) {
  std::printf("%-44s median %6.2f ms  p95 %6.2f ms  max %6.2f ms  (n=%zu)\n", what,
              percentile(ms, 0.5), percentile(ms, 0.95), *std::max_element(ms.begin(), ms.end()),
              ms.size());
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  const std::vector<const char*>& texts = task::allAnnouncements();
  constexpr int kEvents = 30;

  // The pipeline's own latency: the announcer's rate limit and repeat window off (they delay
  // on purpose), no pacing without a device.
  voice::VoiceSettings settings;
  settings.min_interval_s = 0.0;
  settings.repeat_window_s = 0.0;
  voice::Voice v(settings);
  v.setPaceWithoutDevice(false);
  std::printf("audio device: %s; espeak-ng at %d Hz\n", v.hasAudioDevice() ? "yes" : "none",
              voice::Synthesizer::instance().sampleRate());
  eventToFirstSampleMs(v, announcement(texts[0], false));  // warm-up: voice and dictionary
  v.stop();

  std::vector<double> idle, preempt;
  for (int i = 0; i < kEvents; ++i) {
    const double ms =
        eventToFirstSampleMs(v, announcement(texts[std::size_t(i) % texts.size()], false));
    v.stop();
    if (ms >= 0)
      idle.push_back(ms);
  }
  // Paced as if it played: the phase announcement is still being said when the error comes.
  v.setPaceWithoutDevice(true);
  int cut_off = 0;
  QObject::connect(&v, &voice::Voice::utteranceInterrupted, [&](const QString& text) {
    cut_off += text == QLatin1String(task::announce::kSeeHandKeepStill);
  });
  for (int i = 0; i < kEvents; ++i) {
    // A phase announcement is being synthesised and said; an error comes.
    eventToFirstSampleMs(v, announcement(task::announce::kSeeHandKeepStill, false));
    const char* error = task::announce::forFailure(
        task::announce::allFailures()[std::size_t(i) % task::announce::allFailures().size()]);
    const double ms = eventToFirstSampleMs(v, announcement(error, true));
    v.stop();
    if (ms >= 0)
      preempt.push_back(ms);
  }
  if (idle.size() < kEvents || preempt.size() < kEvents) {
    std::printf("FAILED: %zu + %zu of %d events produced samples\n", idle.size(), preempt.size(),
                2 * kEvents);
    return 1;
  }
  report("event -> first sample, voice idle", idle);
  report("event -> first sample, error preempting", preempt);
  std::printf("  (the error cut off the phase announcement %d of %d times)\n", cut_off, kEvents);

  // Real-time factor: synthesis time over audio duration, per language.
  voice::Synthesizer& synth = voice::Synthesizer::instance();
  const std::pair<const char*, std::vector<QString>> languages[] = {
      {"en", {}},
      {"de",
       {QStringLiteral("Bitte halten Sie mir den Gegenstand hin."),
        QStringLiteral("Halt. Sie sind mir zu nahe. Ich fahre zurück."),
        QStringLiteral("Ich habe den Gegenstand. Ich bringe ihn Ihnen.")}},
      {"ru",
       {QString::fromUtf8("Пожалуйста, протяните мне предмет."),
        QString::fromUtf8("Стоп. Вы слишком близко. Я отъезжаю назад."),
        QString::fromUtf8("Я взял предмет. Я несу его вам.")}},
  };
  for (const auto& [lang, own] : languages) {
    std::vector<QString> say = own;
    if (say.empty())
      for (const char* t : texts)
        say.push_back(QString::fromUtf8(t));
    voice::SynthesisParams p;
    p.voice = lang;
    synth.synthesize(say.front(), p);  // load the voice
    double synth_s = 0.0, audio_s = 0.0;
    for (int round = 0; round < 3; ++round)
      for (const QString& s : say) {
        QElapsedTimer t;
        t.start();
        const voice::Pcm pcm = synth.synthesize(s, p);
        synth_s += t.nsecsElapsed() * 1e-9;
        audio_s += pcm.durationS();
      }
    std::printf("synthesis %s: real-time factor %.4f (%.2f s of audio in %.3f s, %zu texts x3)\n",
                lang, synth_s / audio_s, audio_s, synth_s, say.size());
  }
  const double median = percentile(idle, 0.5);
  std::printf("budget: median event -> first sample <= 50 ms: %s\n",
              median <= 50.0 && percentile(preempt, 0.5) <= 50.0 ? "met" : "MISSED");
  return 0;
}
