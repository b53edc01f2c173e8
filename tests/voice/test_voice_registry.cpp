// The announcement registry covers every text the engine says: episodes of each task (truth
// perception, seconds each), and ones that are cancelled, time out, retry and lose vision or
// the link, say nothing outside allAnnouncements() and say how they ended; every
// failure outcome and safety trip has its text there; each is spoken in English.
//
// The translation-completeness test (every announcement translated in each shipped language,
// none unfinished) comes with the .ts files of translations/ (issue 6, later part).

#include <QtTest>
#include <set>
#include <string>

#include "engine/safety/trip.h"
#include "engine/task/announcements.h"
#include "runner/episode.h"
#include "voice/synthesizer.h"

using namespace handover;

namespace {

std::set<std::string> registry() {
  std::set<std::string> all;
  for (const char* t : task::allAnnouncements())
    all.insert(t);
  return all;
}

runner::EpisodeResult truthEpisode(const char* scenario, std::optional<double> cancel_at_s = {}) {
  runner::EpisodeOptions o;
  o.scenario = scenario;
  o.perception = runner::PerceptionMode::Truth;
  o.cancel_at_s = cancel_at_s;
  return runner::runEpisode(o);
}

}  // namespace

class TestVoiceRegistry : public QObject {
  Q_OBJECT

 private slots:
  void registryHasEachTextOnce() {
    const auto& all = task::allAnnouncements();
    QCOMPARE(registry().size(), all.size());
    for (const char* t : all)
      QVERIFY(t && *t);
  }

  void everyFailureAndTripHasAnAnnouncement() {
    const std::set<std::string> all = registry();
    for (const char* f : task::announce::allFailures()) {
      const char* text = task::announce::forFailure(f);
      QVERIFY2(text, f);
      QVERIFY2(all.count(text), text);
    }
    QVERIFY(!task::announce::forFailure(""));
    QVERIFY(!task::announce::forFailure("no-such-failure"));
    using safety::Trip;
    for (Trip t : {Trip::Body, Trip::Hand, Trip::Force, Trip::VisionLost, Trip::StaleState,
                   Trip::LinkLost}) {
      const char* text = task::announce::forTrip(t);
      QVERIFY(text && all.count(text));
      // A trip's outcome says the same as the trip itself.
      QCOMPARE(QString(task::announce::forFailure(safety::tripName(t))), QString(text));
    }
    QVERIFY(!task::announce::forTrip(Trip::None));
  }

  void episodesSayOnlyRegisteredTexts_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<double>("cancel_at_s");
    QTest::addColumn<QString>("failure");
    QTest::addColumn<QString>("also_says");
    QTest::newRow("from-human") << "natural-giver" << -1.0 << ""
                                << QString(task::announce::kGoingHome);
    QTest::newRow("to-human") << "natural-receiver" << -1.0 << ""
                              << QString(task::announce::kHereItIsTakeIt);
    QTest::newRow("cancelled") << "natural-giver" << 12.0 << "cancelled"
                               << QString(task::announce::kHoldObjectOut);
    QTest::newRow("timeout") << "never-releases" << -1.0 << "timeout"
                             << QString(task::announce::kHaveItLetGo);
    QTest::newRow("retry, vision lost")
        << "hand-hidden-long" << -1.0 << "vision_lost" << QString(task::announce::kTryAgain);
    QTest::newRow("link lost") << "link-drop" << -1.0 << "link_lost"
                               << QString(task::announce::kHoldObjectOut);
  }

  void episodesSayOnlyRegisteredTexts() {
    QFETCH(QString, scenario);
    QFETCH(double, cancel_at_s);
    QFETCH(QString, failure);
    QFETCH(QString, also_says);
    const runner::EpisodeResult r = truthEpisode(
        qPrintable(scenario), cancel_at_s >= 0 ? std::optional<double>(cancel_at_s) : std::nullopt);
    QCOMPARE(QString::fromStdString(r.engine.failure), failure);
    const std::set<std::string> all = registry();
    QVERIFY(r.engine.announcements.size() >= 2);
    for (const std::string& a : r.engine.announcements)
      QVERIFY2(all.count(a), a.c_str());
    QVERIFY(std::find(r.engine.announcements.begin(), r.engine.announcements.end(),
                      also_says.toStdString()) != r.engine.announcements.end());
    // Success and failure are said.
    const std::string last = r.engine.announcements.back();
    if (failure.isEmpty())
      QCOMPARE(last, std::string(task::announce::kDone));
    else
      QVERIFY(std::find(r.engine.announcements.begin(), r.engine.announcements.end(),
                        std::string(task::announce::forFailure(failure.toStdString()))) !=
              r.engine.announcements.end());
  }

  void everyAnnouncementCanBeSpoken() {
    voice::Synthesizer& synth = voice::Synthesizer::instance();
    for (const char* t : task::allAnnouncements()) {
      const voice::Pcm pcm = synth.synthesize(QString::fromUtf8(t), voice::SynthesisParams{});
      QVERIFY2(pcm.durationS() > 0.2, t);
    }
  }
};

QTEST_GUILESS_MAIN(TestVoiceRegistry)
#include "test_voice_registry.moc"
