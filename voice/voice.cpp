#include "voice/voice.h"

#include <QCoreApplication>

#include "voice/voice_log.h"

namespace handover::voice {

Voice::Voice(VoiceSettings settings, QObject* parent)
    : QObject(parent),
      settings_(std::move(settings)),
      announcer_({settings_.min_interval_s, settings_.repeat_window_s}),
      output_(this),
      due_(this),
      live_id_(std::make_shared<std::atomic<std::uint64_t>>(0)) {
  clock_.start();
  due_.setSingleShot(true);
  connect(&due_, &QTimer::timeout, this, &Voice::pump);
  connect(&output_, &AudioOutput::drained, this, &Voice::onDrained);
  Synthesizer& synth = Synthesizer::instance();  // espeak-ng starts here, not mid-episode
  if (!synth.available())
    qCWarning(lcVoice, "%s: announcements are not spoken", qPrintable(synth.error()));
  thread_.setObjectName(QStringLiteral("voice"));
  worker_ = new QObject;
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  thread_.start();
}

Voice::~Voice() {
  live_id_->store(0);  // a synthesis under way stops at its next chunk
  thread_.quit();
  thread_.wait();
}

SynthesisParams Voice::params() const {
  SynthesisParams p;
  p.voice = espeakVoiceName(settings_);
  p.rate_wpm = settings_.rate_wpm;
  p.volume = settings_.volume;
  p.pitch = settings_.pitch;
  return p;
}

void Voice::setSettings(const VoiceSettings& settings) {
  const bool mute = settings.muted && !settings_.muted;
  settings_ = settings;
  announcer_.setSettings({settings_.min_interval_s, settings_.repeat_window_s});
  if (mute)
    stop();
}

void Voice::setLanguage(const QString& code) {
  settings_.language = QString::fromLatin1(espeakVoiceFor(code));
}

void Voice::setMuted(bool muted) {
  VoiceSettings s = settings_;
  s.muted = muted;
  setSettings(s);
}

void Voice::onEngineEvent(const task::EngineEvent& event) {
  if (event.kind != task::EngineEvent::Kind::Announcement || event.text.empty())
    return;
  say(QString::fromStdString(event.text), event.priority == task::EngineEvent::Priority::Urgent);
}

void Voice::onEngineEvents(const task::EventQueue& events) {
  for (const task::EngineEvent& e : events)
    onEngineEvent(e);
}

void Voice::say(const QString& source_text, bool urgent) {
  if (settings_.muted || source_text.isEmpty())
    return;
  if (announcer_.push(nowS(), source_text.toStdString(), urgent))
    pump();
}

void Voice::stop() {
  due_.stop();
  const bool was_speaking = announcer_.current().has_value();
  announcer_.clear();
  if (was_speaking) {
    cutOff();
    emit utteranceInterrupted(text_);
  }
}

void Voice::cutOff() {
  live_id_->store(0);
  output_.stop();
}

void Voice::pump() {
  const Announcer::Step step = announcer_.poll(nowS());
  if (step.interrupt) {
    cutOff();
    emit utteranceInterrupted(text_);
  }
  if (step.start)
    begin(*step.start);
  due_.stop();
  if (const auto due_s = announcer_.nextDueS())
    due_.start(std::max(0, int((*due_s - nowS()) * 1000.0) + 1));
}

void Voice::begin(const Utterance& u) {
  text_ = QCoreApplication::translate("Announcement", u.text.c_str());
  first_chunk_ = true;
  live_id_->store(u.id);
  Synthesizer& synth = Synthesizer::instance();
  output_.begin(synth.sampleRate());
  emit utteranceStarted(text_, u.urgent);
  // Synthesis on the voice thread; its chunks come back here as queued calls (Qt drops those
  // still queued when this Voice goes; onChunk ignores those of an utterance cut off).
  Voice* self = this;  // outlives the thread: ~Voice joins it first
  const std::uint64_t id = u.id;
  const QString text = text_;
  const SynthesisParams p = params();
  auto live = live_id_;
  QMetaObject::invokeMethod(
      worker_,
      [self, id, text, p, live] {
        if (live->load() != id)
          return;  // cut off before it began
        Synthesizer& s = Synthesizer::instance();
        const bool ok = s.synthesize(text, p, [&](const qint16* samples, int n) {
          if (live->load() != id)
            return false;
          QByteArray bytes(reinterpret_cast<const char*>(samples), qsizetype(n) * 2);
          QMetaObject::invokeMethod(
              self, [self, id, bytes] { self->onChunk(id, bytes); }, Qt::QueuedConnection);
          return true;
        });
        QMetaObject::invokeMethod(
            self, [self, id, ok] { self->onSynthesized(id, ok); }, Qt::QueuedConnection);
      },
      Qt::QueuedConnection);
}

void Voice::onChunk(std::uint64_t id, const QByteArray& pcm) {
  if (id != live_id_->load())
    return;
  samples_synthesized_ += pcm.size() / 2;
  output_.append(pcm);
  if (first_chunk_) {
    first_chunk_ = false;
    emit firstSamplesReady(text_);
  }
}

void Voice::onSynthesized(std::uint64_t id, bool ok) {
  if (id != live_id_->load())
    return;
  if (!ok && !warned_synthesis_) {
    warned_synthesis_ = true;  // once: a broken voice must not flood the log
    qCWarning(lcVoice, "cannot say \"%s\": %s", qPrintable(text_),
              qPrintable(Synthesizer::instance().error()));
  }
  output_.end();
}

void Voice::onDrained() {
  live_id_->store(0);
  announcer_.finished(nowS());
  emit utteranceFinished(text_);
  pump();
}

}  // namespace handover::voice
