// espeak-ng synthesis (each shipped language), chunking and aborting, WAV files, and the
// runner's announcement recorder.

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "voice/announcement_recorder.h"
#include "voice/synthesizer.h"
#include "voice/voice_settings.h"
#include "voice/wav.h"

using namespace handover::voice;

namespace {

SynthesisParams paramsFor(const char* language) {
  SynthesisParams p;
  p.voice = espeakVoiceFor(QString::fromLatin1(language));
  return p;
}

double rms(const Pcm& pcm) {
  double sum = 0.0;
  for (qint16 s : pcm.samples)
    sum += double(s) * s;
  return pcm.samples.empty() ? 0.0 : std::sqrt(sum / double(pcm.samples.size()));
}

}  // namespace

class TestVoiceSynth : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY2(Synthesizer::instance().available(), qPrintable(Synthesizer::instance().error()));
    QVERIFY(Synthesizer::instance().sampleRate() >= 8000);
  }

  void plausibleLengthInEachLanguage_data() {
    QTest::addColumn<QString>("language");
    QTest::addColumn<QString>("short_text");
    QTest::addColumn<QString>("long_text");
    QTest::newRow("en") << "en"
                        << "Done."
                        << "I have the object. I am bringing it to you.";
    QTest::newRow("de") << "de"
                        << "Fertig."
                        << "Ich habe den Gegenstand. Ich bringe ihn Ihnen.";
    QTest::newRow("ru") << "ru" << QString::fromUtf8("Готово.")
                        << QString::fromUtf8("Я взял предмет. Я несу его вам.");
  }

  void plausibleLengthInEachLanguage() {
    QFETCH(QString, language);
    QFETCH(QString, short_text);
    QFETCH(QString, long_text);
    Synthesizer& synth = Synthesizer::instance();
    const SynthesisParams p = paramsFor(qPrintable(language));
    const Pcm a = synth.synthesize(short_text, p);
    const Pcm b = synth.synthesize(long_text, p);
    QVERIFY2(!a.samples.empty() && !b.samples.empty(), qPrintable(synth.error()));
    QCOMPARE(a.sample_rate, synth.sampleRate());
    // Speech, not silence.
    QVERIFY(rms(b) > 300.0);
    // Duration grows with the text, at a speaking pace (~10–20 characters a second at the
    // default rate; a margin for the pause at the end and the language).
    QVERIFY2(b.durationS() > 2.0 * a.durationS(),
             qPrintable(QString("%1 s vs %2 s").arg(b.durationS()).arg(a.durationS())));
    const double chars_per_s = long_text.size() / b.durationS();
    qInfo("%s: %.2f s for %lld characters: %.1f characters/s", qPrintable(language), b.durationS(),
          qlonglong(long_text.size()), chars_per_s);
    QVERIFY2(chars_per_s > 8.0 && chars_per_s < 25.0, qPrintable(QString::number(chars_per_s)));
  }

  void fasterRateIsShorterAndVolumeIsLouder() {
    Synthesizer& synth = Synthesizer::instance();
    const QString text = QStringLiteral("Please hold out your open hand.");
    SynthesisParams slow = paramsFor("en");
    slow.rate_wpm = 120;
    SynthesisParams fast = paramsFor("en");
    fast.rate_wpm = 300;
    QVERIFY(synth.synthesize(text, fast).durationS() <
            0.7 * synth.synthesize(text, slow).durationS());
    SynthesisParams quiet = paramsFor("en");
    quiet.volume = 30;
    SynthesisParams loud = paramsFor("en");
    loud.volume = 150;
    QVERIFY(rms(synth.synthesize(text, quiet)) < 0.5 * rms(synth.synthesize(text, loud)));
  }

  void samplesComeInChunksBeforeTheEnd() {
    Synthesizer& synth = Synthesizer::instance();
    const QString text = QStringLiteral("I see your hand. Please keep it still.");
    int chunks = 0;
    std::size_t total = 0;
    QVERIFY(synth.synthesize(text, paramsFor("en"), [&](const qint16*, int n) {
      ++chunks;
      total += std::size_t(n);
      return true;
    }));
    QVERIFY2(chunks > 10, qPrintable(QString::number(chunks)));
    // The chunks are the whole utterance (espeak's length varies by a few ms between runs).
    const double whole = double(synth.synthesize(text, paramsFor("en")).samples.size());
    QVERIFY2(std::abs(double(total) - whole) < 0.05 * whole,
             qPrintable(QString("%1 vs %2").arg(total).arg(whole)));
    // Returning false stops it: an error preempts the utterance.
    int after_stop = 0;
    QVERIFY(synth.synthesize(text, paramsFor("en"), [&](const qint16*, int) {
      ++after_stop;
      return false;
    }));
    QCOMPARE(after_stop, 1);
  }

  void unknownVoiceFailsAndTheNextWorks() {
    Synthesizer& synth = Synthesizer::instance();
    SynthesisParams bad;
    bad.voice = "no-such-voice";
    QVERIFY(synth.synthesize(QStringLiteral("Done."), bad).samples.empty());
    QVERIFY(synth.error().contains("no-such-voice"));
    QVERIFY(!synth.synthesize(QStringLiteral("Done."), paramsFor("en")).samples.empty());
  }

  void espeakVoicePerLanguage() {
    QCOMPARE(QString(espeakVoiceFor("en")), QString("en"));
    QCOMPARE(QString(espeakVoiceFor("de")), QString("de"));
    QCOMPARE(QString(espeakVoiceFor("de_DE")), QString("de"));
    QCOMPARE(QString(espeakVoiceFor("ru")), QString("ru"));
    QCOMPARE(QString(espeakVoiceFor("fr")), QString("en"));
  }

  void variantIsAVoice() {
    VoiceSettings s;
    QCOMPARE(espeakVoiceName(s), std::string("en"));
    s.language = "ru";
    s.variant = "f3";
    QCOMPARE(espeakVoiceName(s), std::string("ru+f3"));
    SynthesisParams p;
    p.voice = espeakVoiceName(s);
    const Pcm female = Synthesizer::instance().synthesize(QString::fromUtf8("Готово."), p);
    QVERIFY2(!female.samples.empty(), qPrintable(Synthesizer::instance().error()));
  }

  void wavParsesBack() {
    const Pcm pcm = Synthesizer::instance().synthesize(QStringLiteral("Done."), paramsFor("en"));
    QTemporaryDir dir;
    const QString path = dir.filePath("done.wav");
    QString error;
    QVERIFY2(writeWav(path, pcm, &error), qPrintable(error));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    QCOMPARE(bytes.size(), qsizetype(44 + 2 * pcm.samples.size()));
    QCOMPARE(bytes.left(4), QByteArray("RIFF"));
    QCOMPARE(bytes.mid(8, 4), QByteArray("WAVE"));
    WavInfo info;
    const std::optional<Pcm> back = readWav(path, &info);
    QVERIFY(back);
    QCOMPARE(info.channels, 1);
    QCOMPARE(info.bits_per_sample, 16);
    QCOMPARE(info.sample_rate, pcm.sample_rate);
    QCOMPARE(info.frames, qint64(pcm.samples.size()));
    QVERIFY(back->samples == pcm.samples);
    QVERIFY(!QDir(dir.path()).entryList(QDir::Files).filter(".tmp").size());
  }

  void wavSkipsUnknownChunksAndRejectsOthers() {
    Pcm pcm;
    pcm.sample_rate = 16000;
    pcm.samples = {0, 1, -1, 32767, -32768};
    QByteArray b = wavBytes(pcm);
    // A LIST chunk (odd size, padded) between fmt and data, as other writers put it.
    QByteArray list(
        "LIST\x03\x00\x00\x00"
        "abc\x00",
        12);
    b.insert(36, list);
    b.replace(4, 4, QByteArray("\x00\x00\x00\x00", 4));
    const std::optional<Pcm> back = parseWav(b);
    QVERIFY(back);
    QVERIFY(back->samples == pcm.samples);
    QVERIFY(!parseWav(QByteArray("not a wav file at all")));
    QVERIFY(!parseWav(wavBytes(pcm).left(30)));  // truncated in the fmt chunk
  }

  void recorderWritesWavsAndIndex() {
    AnnouncementRecorder rec;
    rec.add(3.728, "Please hold the object out to me.");
    rec.add(30.3, "Done.");
    QTemporaryDir dir;
    const QString sub = dir.filePath("episode");
    VoiceSettings settings;
    rec.save(sub.toStdString(), settings);
    QCOMPARE(QString::fromStdString(AnnouncementRecorder::fileName(1, 3.728)),
             QString("announce_01_3.73s.wav"));
    const QStringList wavs = QDir(sub).entryList({"*.wav"}, QDir::Files, QDir::Name);
    QCOMPARE(wavs, QStringList({"announce_01_3.73s.wav", "announce_02_30.30s.wav"}));
    std::vector<double> durations;
    for (const QString& w : wavs) {
      const std::optional<Pcm> pcm = readWav(QDir(sub).filePath(w));
      QVERIFY(pcm && !pcm->samples.empty());
      durations.push_back(pcm->durationS());
    }
    QVERIFY(durations[0] > 2.0 * durations[1]);
    QFile csv(QDir(sub).filePath("announcements.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = csv.readAll().split('\n');
    QCOMPARE(lines.value(0), QByteArray("t_s,text,file"));
    QCOMPARE(lines.value(1),
             QByteArray("3.728,\"Please hold the object out to me.\",announce_01_3.73s.wav"));
    QCOMPARE(lines.value(2), QByteArray("30.300,\"Done.\",announce_02_30.30s.wav"));
  }
};

QTEST_GUILESS_MAIN(TestVoiceSynth)
#include "test_voice_synth.moc"
