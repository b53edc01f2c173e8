#pragma once
// Playback of one utterance at a time through Qt Multimedia's QAudioSink, fed in chunks as
// they are synthesised. Without an audio device (CI, a server, this machine) the samples go
// nowhere, at the pace they would play, so the voice's timing (rate limit, preemption) is the
// same with or without a sound card; the process says so once, in one log line.

#include <QAudioFormat>
#include <QByteArray>
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

class QAudioSink;
class QIODevice;

namespace handover::voice {

/// Whether this process has an audio output. Probes once (Qt's own "cannot connect" noise is
/// kept off stderr) and logs one line when there is none. Needs a QCoreApplication.
bool audioOutputAvailable();

class AudioOutput : public QObject {
  Q_OBJECT
 public:
  explicit AudioOutput(QObject* parent = nullptr);
  ~AudioOutput() override;

  bool hasDevice() const { return has_device_; }
  /// Without a device: true (default) takes as long as the audio would sound; false ends at
  /// once (the runner and tests that only count utterances).
  void setPaceWithoutDevice(bool pace) { pace_ = pace; }

  /// A new utterance (cuts off one still playing).
  void begin(int sample_rate);
  void append(const QByteArray& pcm16);
  /// No more samples for this utterance: drained() follows once they have been played.
  void end();
  /// Silences at once; no drained() for the utterance cut off.
  void stop();
  bool busy() const { return active_; }

 signals:
  void drained();

 private:
  void tick();
  void finish();
  double queuedS() const;

  bool has_device_ = false;
  bool pace_ = true;
  bool active_ = false;
  bool ended_ = false;
  int sample_rate_ = 0;
  qint64 total_bytes_ = 0;
  QByteArray pending_;  ///< Not yet taken by the sink.
  QElapsedTimer clock_;
  QTimer timer_;                ///< Feeds the sink, or ends the silent utterance on time.
  QAudioSink* sink_ = nullptr;  ///< Qt parent-owned.
  QIODevice* io_ = nullptr;
  QAudioFormat format_;
};

}  // namespace handover::voice
