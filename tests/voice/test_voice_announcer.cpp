// The announcer's queue on a handed clock: errors preempt, speech never overlaps, repeats
// merge, the rate limit holds and keeps the newest.

#include <QtTest>
#include <string>
#include <vector>

#include "voice/announcer.h"

using handover::voice::Announcer;
using handover::voice::AnnouncerSettings;
using handover::voice::Utterance;

namespace {

/// Plays the announcer like the voice does: each utterance lasts `length_s`, polled every
/// `tick_s`; records what started when.
struct Player {
  Player(Announcer& announcer, double length) : a(announcer), length_s(length) {}
  Announcer& a;
  double length_s;
  double ends_s = -1.0;
  std::vector<std::pair<double, Utterance>> started;
  std::vector<Utterance> interrupted;

  void apply(double now_s, const Announcer::Step& step) {
    if (step.interrupt) {
      interrupted.push_back(*step.interrupt);
      ends_s = -1.0;
    }
    if (step.start) {
      QVERIFY2(ends_s < 0.0, "a new utterance while one is still being said");
      started.emplace_back(now_s, *step.start);
      ends_s = now_s + length_s;
    }
  }
  void push(double now_s, const std::string& text, bool urgent = false) {
    a.push(now_s, text, urgent);
    apply(now_s, a.poll(now_s));
  }
  void advance(double now_s) {
    if (ends_s >= 0.0 && now_s >= ends_s) {
      ends_s = -1.0;
      a.finished(now_s);
    }
    apply(now_s, a.poll(now_s));
  }
};

}  // namespace

class TestVoiceAnnouncer : public QObject {
  Q_OBJECT

 private slots:
  void firstAnnouncementStartsAtOnce() {
    Announcer a;
    QVERIFY(a.push(0.0, "Please hold the object out to me.", false));
    const Announcer::Step s = a.poll(0.0);
    QVERIFY(!s.interrupt);
    QVERIFY(s.start);
    QCOMPARE(s.start->text, std::string("Please hold the object out to me."));
    QVERIFY(!s.start->urgent);
    QVERIFY(a.current());
    QVERIFY(!a.poll(0.1).start);  // nothing else to say
  }

  void errorPreemptsPhaseAnnouncement() {
    Announcer a;
    a.push(0.0, "I see it. Please keep your hand still.", false);
    const std::uint64_t phase_id = a.poll(0.0).start->id;
    a.push(0.5, "Stop. You are too close to me. I am moving back.", true);
    const Announcer::Step s = a.poll(0.5);
    QVERIFY(s.interrupt);
    QCOMPARE(s.interrupt->id, phase_id);
    QVERIFY(s.start);
    QVERIFY(s.start->urgent);
    QCOMPARE(s.start->text, std::string("Stop. You are too close to me. I am moving back."));
  }

  void errorDropsWaitingPhaseAnnouncements() {
    // What the robot was about to say no longer holds once an error came.
    Announcer a;
    a.push(0.0, "phase one", false);
    a.poll(0.0);
    a.push(0.1, "phase two", false);  // waits (speaking)
    QCOMPARE(a.waiting(), std::size_t(1));
    a.push(0.2, "error", true);
    const Announcer::Step s = a.poll(0.2);
    QCOMPARE(s.interrupt->text, std::string("phase one"));
    QCOMPARE(s.start->text, std::string("error"));
    QCOMPARE(a.waiting(), std::size_t(0));
    a.finished(2.0);
    QVERIFY(!a.poll(10.0).start);
  }

  void errorsDoNotCutEachOff() {
    Announcer a;
    a.push(0.0, "error one", true);
    a.poll(0.0);
    a.push(0.1, "error two", true);
    const Announcer::Step s = a.poll(0.1);
    QVERIFY(!s.interrupt);
    QVERIFY(!s.start);
    a.finished(1.0);
    const Announcer::Step next = a.poll(1.0);
    QVERIFY(next.start);
    QCOMPARE(next.start->text, std::string("error two"));
  }

  void urgentRepeatOfNormalIsSaidUrgently() {
    Announcer a;
    a.push(0.0, "same", false);
    a.poll(0.0);
    QVERIFY(a.push(0.1, "same", true));
    const Announcer::Step s = a.poll(0.1);
    QVERIFY(s.interrupt && s.start && s.start->urgent);
  }

  void burstOfIdenticalGivesOneUtterance() {
    Announcer a({1.5, 5.0});
    Player p(a, 1.0);
    for (int i = 0; i < 50; ++i)  // 50 identical events within 2.5 s
      p.push(i * 0.05, "I see your hand. Please keep it still.");
    for (double t = 2.5; t < 4.0; t += 0.05)
      p.advance(t);
    QCOMPARE(p.started.size(), std::size_t(1));
    QCOMPARE(a.merged(), 49);
    // Long after the window, the same text is said again.
    p.push(20.0, "I see your hand. Please keep it still.");
    QCOMPARE(p.started.size(), std::size_t(2));
  }

  void repeatAfterTheWindowIsSaid() {
    Announcer a({0.0, 5.0});
    Player p(a, 1.0);
    p.push(0.0, "x");
    p.advance(1.0);    // said, ended at 1.0
    p.push(5.5, "x");  // 4.5 s after the end: merged
    p.push(6.5, "x");  // 5.5 s after: said
    QCOMPARE(p.started.size(), std::size_t(2));
    QCOMPARE(p.started.back().first, 6.5);
  }

  void rateLimitHoldsAndKeepsTheNewest() {
    // The hand wanders between zones: a different normal announcement every 0.2 s for 10 s.
    const double interval = 1.5;
    Announcer a({interval, 5.0});
    Player p(a, 0.4);
    const char* texts[] = {"zone a", "zone b", "zone c", "zone d"};
    double t = 0.0;
    for (int i = 0; i < 50; ++i, t += 0.2) {
      p.push(t, texts[i % 4]);
      for (double u = t; u < t + 0.2 - 1e-9; u += 0.01)
        p.advance(u);
    }
    const std::string last = texts[49 % 4];
    for (; t < 15.0; t += 0.01)
      p.advance(t);
    QVERIFY2(p.started.size() <= std::size_t(10.0 / interval) + 2,
             qPrintable(QString::number(p.started.size())));
    QVERIFY(p.started.size() >= 3);
    for (std::size_t i = 1; i < p.started.size(); ++i)
      QVERIFY2(
          p.started[i].first - p.started[i - 1].first >= interval - 1e-9,
          qPrintable(
              QString("starts %1 and %2").arg(p.started[i - 1].first).arg(p.started[i].first)));
    // Of what waited, the newest was said: the last thing said is the last pushed.
    QCOMPARE(p.started.back().second.text, last);
    QVERIFY(a.replaced() > 0);
  }

  void nextDueIsTheRateLimitsEnd() {
    Announcer a({2.0, 5.0});
    a.push(0.0, "one", false);
    a.poll(0.0);
    a.push(0.2, "two", false);
    QVERIFY(!a.nextDueS());  // speaking: due when it ends
    a.finished(0.8);
    QVERIFY(!a.poll(0.8).start);  // too soon after "one"
    QVERIFY(a.nextDueS());
    QCOMPARE(*a.nextDueS(), 2.0);
    QVERIFY(!a.poll(1.99).start);
    QCOMPARE(a.poll(2.0).start->text, std::string("two"));
  }

  void urgentIgnoresTheRateLimit() {
    Announcer a({10.0, 5.0});
    a.push(0.0, "one", false);
    a.poll(0.0);
    a.finished(0.5);
    a.push(0.6, "error", true);
    QVERIFY(a.poll(0.6).start);
  }

  void clearForgetsEverything() {
    Announcer a;
    a.push(0.0, "one", false);
    a.poll(0.0);
    a.push(0.1, "e1", true);
    a.push(0.1, "two", false);
    a.clear();
    QVERIFY(!a.current());
    QCOMPARE(a.waiting(), std::size_t(0));
    QVERIFY(!a.poll(100.0).start);
  }

  void emptyTextIsIgnored() {
    Announcer a;
    QVERIFY(!a.push(0.0, "", true));
    QVERIFY(!a.poll(0.0).start);
  }
};

QTEST_GUILESS_MAIN(TestVoiceAnnouncer)
#include "test_voice_announcer.moc"
