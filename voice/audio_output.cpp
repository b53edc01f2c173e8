#include "voice/audio_output.h"

#include <QAudioDevice>
#include <QAudioSink>
#include <QCoreApplication>
#include <QLoggingCategory>
#include <QMediaDevices>
#include <algorithm>

#include "voice/voice_log.h"

namespace handover::voice {
namespace {

QtMessageHandler g_previous_handler = nullptr;  // only while probing, on one thread

// Qt's PulseAudio backend reports a missing server on stderr; the one line below says it
// better.
void quietProbe(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  if (message.startsWith(QLatin1String("PulseAudioService")))
    return;
  if (g_previous_handler)
    g_previous_handler(type, context, message);
}

}  // namespace

bool audioOutputAvailable() {
  static const bool available = [] {
    g_previous_handler = qInstallMessageHandler(&quietProbe);
    const QAudioDevice device = QMediaDevices::defaultAudioOutput();
    qInstallMessageHandler(g_previous_handler);
    g_previous_handler = nullptr;
    if (device.isNull())
      qCWarning(lcVoice, "no audio output device: announcements are synthesised but not played");
    return !device.isNull();
  }();
  return available;
}

AudioOutput::AudioOutput(QObject* parent)
    : QObject(parent), has_device_(audioOutputAvailable()), timer_(this) {
  timer_.setSingleShot(false);
  connect(&timer_, &QTimer::timeout, this, &AudioOutput::tick);
}

AudioOutput::~AudioOutput() {
  if (sink_)
    sink_->stop();
}

double AudioOutput::queuedS() const {
  return sample_rate_ > 0 ? double(total_bytes_) / (2.0 * sample_rate_) : 0.0;
}

void AudioOutput::begin(int sample_rate) {
  stop();
  active_ = true;
  ended_ = false;
  sample_rate_ = sample_rate;
  total_bytes_ = 0;
  pending_.clear();
  clock_.start();
  if (!has_device_) {
    timer_.stop();
    return;
  }
  QAudioFormat format;
  format.setSampleRate(sample_rate);
  format.setChannelCount(1);
  format.setSampleFormat(QAudioFormat::Int16);
  if (!sink_ || format != format_) {
    const QAudioDevice device = QMediaDevices::defaultAudioOutput();
    if (device.isNull() || !device.isFormatSupported(format)) {
      qCWarning(lcVoice, "the audio output cannot play 16-bit mono at %d Hz: not playing",
                sample_rate);
      has_device_ = false;
      return;
    }
    delete sink_;
    sink_ = new QAudioSink(device, format, this);
    format_ = format;
  }
  io_ = sink_->start();
  if (!io_) {
    qCWarning(lcVoice, "the audio output could not start: not playing");
    has_device_ = false;
    return;
  }
  timer_.start(10);
}

void AudioOutput::append(const QByteArray& pcm16) {
  if (!active_)
    return;
  total_bytes_ += pcm16.size();
  if (has_device_ && io_)
    pending_.append(pcm16);
}

void AudioOutput::end() {
  if (!active_)
    return;
  ended_ = true;
  if (!has_device_) {
    // Nowhere to play: end when the audio would have ended.
    const double left_s = pace_ ? std::max(0.0, queuedS() - clock_.elapsed() * 1e-3) : 0.0;
    timer_.stop();
    timer_.setSingleShot(true);
    timer_.start(int(left_s * 1000.0 + 0.5));
    return;
  }
  tick();
}

void AudioOutput::stop() {
  timer_.stop();
  timer_.setSingleShot(false);
  active_ = false;
  ended_ = false;
  pending_.clear();
  if (sink_ && io_) {
    sink_->stop();
    io_ = nullptr;
  }
}

void AudioOutput::finish() {
  stop();
  emit drained();
}

void AudioOutput::tick() {
  if (!active_)
    return;
  if (!has_device_ || !sink_ || !io_) {
    if (ended_)
      finish();
    return;
  }
  if (!pending_.isEmpty()) {
    const qsizetype n = std::min<qsizetype>(pending_.size(), sink_->bytesFree() & ~qsizetype(1));
    if (n > 0) {
      const qint64 written = io_->write(pending_.constData(), n);
      if (written > 0)
        pending_.remove(0, written);
    }
  }
  if (!ended_ || !pending_.isEmpty())
    return;
  // All handed to the sink: done once it has played it out (or, if the device stalls, a
  // moment after it should have).
  const double played_s = sink_->processedUSecs() * 1e-6;
  if (played_s >= queuedS() - 0.005 || sink_->state() == QAudio::IdleState ||
      clock_.elapsed() * 1e-3 > queuedS() + 1.0)
    finish();
}

}  // namespace handover::voice
