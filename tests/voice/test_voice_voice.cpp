// The Voice pipeline offscreen, with no sound card: engine events in, utterances out; errors
// preempt, bursts merge, mute says nothing, the missing device is one log line.

#include <unistd.h>

#include <QSignalSpy>
#include <QTemporaryFile>
#include <QTranslator>
#include <QtTest>

#include "engine/task/announcements.h"
#include "voice/voice.h"

using namespace handover;
using voice::Voice;
using voice::VoiceSettings;

namespace {

QStringList g_messages;  // everything Qt logged while the first Voice came up

void collect(QtMsgType, const QMessageLogContext&, const QString& message) {
  g_messages << message;
}

task::EngineEvent announcement(const char* text, bool urgent = false) {
  task::EngineEvent e;
  e.kind = task::EngineEvent::Kind::Announcement;
  e.text = text;
  e.priority = urgent ? task::EngineEvent::Priority::Urgent : task::EngineEvent::Priority::Normal;
  return e;
}

/// Says "Done." in German; everything else stays English.
class GermanDone : public QTranslator {
 public:
  bool isEmpty() const override { return false; }
  QString translate(const char* context, const char* source, const char*, int) const override {
    if (QByteArray(context) == "Announcement" && QByteArray(source) == "Done.")
      return QStringLiteral("Fertig.");
    return {};
  }
};

}  // namespace

class TestVoiceVoice : public QObject {
  Q_OBJECT

 private slots:
  void noAudioDeviceIsOneLogLine() {
    // The first Voice of the process probes the device: capture Qt's log and the raw stderr
    // (ALSA and PulseAudio write there directly) while it comes up and speaks.
    QTemporaryFile err_file;
    QVERIFY(err_file.open());
    fflush(stderr);
    const int saved = dup(2);
    dup2(err_file.handle(), 2);
    QtMessageHandler previous = qInstallMessageHandler(&collect);
    bool has_device = false;
    {
      Voice v;
      v.setPaceWithoutDevice(false);
      has_device = v.hasAudioDevice();
      QSignalSpy finished(&v, &Voice::utteranceFinished);
      v.onEngineEvent(announcement(task::announce::kDone));
      QVERIFY(finished.wait(10000));
      Voice second;  // probes no more
      second.setPaceWithoutDevice(false);
      second.say(task::announce::kDone);
      QVERIFY(QSignalSpy(&second, &Voice::utteranceFinished).wait(10000));
    }
    qInstallMessageHandler(previous);
    fflush(stderr);
    dup2(saved, 2);
    ::close(saved);
    const QByteArray raw = err_file.readAll();
    QVERIFY2(raw.isEmpty(), raw.constData());
    if (has_device) {
      QVERIFY2(g_messages.isEmpty(), qPrintable(g_messages.join('\n')));
    } else {
      QCOMPARE(g_messages.size(), 1);
      QVERIFY2(g_messages.front().contains("no audio output device"),
               qPrintable(g_messages.front()));
    }
  }

  void errorPreemptsPhaseAnnouncement() {
    Voice v;
    QSignalSpy started(&v, &Voice::utteranceStarted);
    QSignalSpy interrupted(&v, &Voice::utteranceInterrupted);
    QSignalSpy finished(&v, &Voice::utteranceFinished);
    v.onEngineEvent(announcement(task::announce::kSeeHandKeepStill));
    QVERIFY(v.speaking());
    v.onEngineEvent(announcement(task::announce::kTooClose, true));
    QCOMPARE(interrupted.size(), 1);
    QCOMPARE(interrupted.at(0).at(0).toString(), QString(task::announce::kSeeHandKeepStill));
    QCOMPARE(started.size(), 2);
    QCOMPARE(started.at(1).at(0).toString(), QString(task::announce::kTooClose));
    QCOMPARE(started.at(1).at(1).toBool(), true);
    // The error is said to its end (paced as if it played: a few seconds).
    QVERIFY(finished.wait(15000));
    QCOMPARE(finished.at(0).at(0).toString(), QString(task::announce::kTooClose));
    QCOMPARE(started.size(), 2);  // the phase announcement is not said again
    QVERIFY(v.samplesSynthesized() > 0);
  }

  void burstOfIdenticalEventsGivesOneUtterance() {
    Voice v;
    v.setPaceWithoutDevice(false);
    QSignalSpy started(&v, &Voice::utteranceStarted);
    QSignalSpy finished(&v, &Voice::utteranceFinished);
    task::EventQueue burst;
    for (int i = 0; i < 20; ++i)
      burst.push_back(announcement(task::announce::kHoldHandOut));
    v.onEngineEvents(burst);
    QVERIFY(finished.wait(10000));
    for (int i = 0; i < 5; ++i)  // more of the same right after: still merged
      v.onEngineEvent(announcement(task::announce::kHoldHandOut));
    QTest::qWait(200);
    QCOMPARE(started.size(), 1);
    QCOMPARE(finished.size(), 1);
  }

  void otherEventsAreNotSpoken() {
    Voice v;
    QSignalSpy started(&v, &Voice::utteranceStarted);
    task::EngineEvent e = announcement("timeout: phase approach timed out");
    e.kind = task::EngineEvent::Kind::Error;
    v.onEngineEvent(e);
    e.kind = task::EngineEvent::Kind::PhaseChanged;
    v.onEngineEvent(e);
    QCOMPARE(started.size(), 0);
    QVERIFY(!v.speaking());
  }

  void muteSynthesisesAndPlaysNothing() {
    VoiceSettings s;
    s.muted = true;
    Voice v(s);
    QSignalSpy started(&v, &Voice::utteranceStarted);
    v.onEngineEvent(announcement(task::announce::kHoldObjectOut));
    v.onEngineEvent(announcement(task::announce::kTooClose, true));
    QTest::qWait(300);
    QCOMPARE(started.size(), 0);
    QCOMPARE(v.samplesSynthesized(), qint64(0));
    // Muting while it speaks cuts it off; unmuted, it speaks again.
    v.setMuted(false);
    QSignalSpy interrupted(&v, &Voice::utteranceInterrupted);
    QSignalSpy first(&v, &Voice::firstSamplesReady);
    v.say(task::announce::kHoldObjectOut);
    QVERIFY(first.wait(5000));
    v.setMuted(true);
    QCOMPARE(interrupted.size(), 1);
    QVERIFY(!v.speaking());
    const qint64 samples = v.samplesSynthesized();
    QTest::qWait(300);
    QCOMPARE(v.samplesSynthesized(), samples);  // the cut-off synthesis delivers nothing more
  }

  void translatesAndSpeaksTheLanguage() {
    GermanDone german;
    QCoreApplication::installTranslator(&german);
    Voice v;
    v.setPaceWithoutDevice(false);
    v.setLanguage("de");
    QCOMPARE(v.settings().language, QString("de"));
    QSignalSpy started(&v, &Voice::utteranceStarted);
    QSignalSpy finished(&v, &Voice::utteranceFinished);
    v.say(task::announce::kDone);
    QVERIFY(finished.wait(10000));
    QCOMPARE(started.at(0).at(0).toString(), QString("Fertig."));
    QVERIFY(v.samplesSynthesized() > 0);
    QCoreApplication::removeTranslator(&german);
    v.setLanguage("ru");
    QCOMPARE(v.settings().language, QString("ru"));
    v.setLanguage("xx");
    QCOMPARE(v.settings().language, QString("en"));
  }

  void stopSilencesAndForgets() {
    Voice v;
    QSignalSpy started(&v, &Voice::utteranceStarted);
    QSignalSpy interrupted(&v, &Voice::utteranceInterrupted);
    v.say(task::announce::kBringingIt);
    v.say(task::announce::kTooClose, true);
    v.say(task::announce::kCannotSeeYou, true);
    v.stop();
    QVERIFY(!v.speaking());
    QCOMPARE(interrupted.size(), 2);  // the phase one by the error, the error by stop()
    QTest::qWait(300);
    QCOMPARE(started.size(), 2);  // the second error waited and was forgotten
  }
};

QTEST_GUILESS_MAIN(TestVoiceVoice)
#include "test_voice_voice.moc"
