// The console's engine worker without any widget (the core the window is a view of): it keeps
// the simulation's pace while the GUI thread is frozen, pauses the clock, refuses bad
// configurations with a message naming the field, and ends on an emergency stop at once.

#include <QSignalSpy>
#include <QTest>
#include <QThread>
#include <chrono>
#include <thread>

#include "gui/session/engine_session.h"
#include "session_worker.h"

using namespace handover;
using namespace handover::console;

namespace {

SessionConfig truthConfig(double speed) {
  SessionConfig c;
  c.scenario = "natural-giver";
  c.perception = runner::PerceptionMode::Truth;
  c.speed = speed;
  c.overview_hz = 0.0;
  return c;
}

using Worker = test::SessionWorker;

}  // namespace

class TestConsoleSession : public QObject {
  Q_OBJECT

 private slots:
  void frozenGuiDoesNotStallTheEngine() {
    Worker w;
    w.start(truthConfig(1.0));
    QVERIFY(w.waitState(SessionState::Running, 30000));
    SessionUpdate u;
    w.store.take(u);
    // The GUI thread freezes for 1.5 s: no events processed, nothing taken.
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    w.store.take(u);
    QVERIFY(!u.samples.empty());
    QVERIFY(!u.samples_dropped);
    const double span = u.samples.back().t_s - u.samples.front().t_s;
    // The simulation kept real time meanwhile (a loose bound: the machine is shared), and it
    // left no cycle out: one sample per 4 ms control cycle.
    QVERIFY2(span > 1.0, qPrintable(QString::number(span)));
    const double per_cycle = span / static_cast<double>(u.samples.size() - 1);
    QVERIFY2(std::abs(per_cycle - 0.004) < 1e-6, qPrintable(QString::number(per_cycle)));
    // Nothing raced ahead of the wall clock either.
    QVERIFY2(span < 2.5, qPrintable(QString::number(span)));
  }

  void pauseStopsTheClockAndResumeGoesOn() {
    Worker w;
    w.start(truthConfig(0.0));
    QVERIFY(w.waitState(SessionState::Running, 30000));
    w.session->requestPause(true);
    QVERIFY(w.waitState(SessionState::Paused, 5000));
    SessionUpdate u;
    QTest::qWait(100);
    w.store.take(u);
    QTest::qWait(400);
    w.store.take(u);
    QVERIFY2(u.samples.empty(), qPrintable(QString::number(u.samples.size())));
    w.session->requestPause(false);
    QVERIFY(w.waitState(SessionState::Running, 5000));
    QTest::qWait(300);
    w.store.take(u);
    QVERIFY(!u.samples.empty());
  }

  void badConfigurationsNameTheField_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<QString>("object");
    QTest::addColumn<QString>("task");
    QTest::addColumn<QString>("names");
    QTest::newRow("scenario") << "no-such-scenario"
                              << ""
                              << "from-human"
                              << "scenario";
    QTest::newRow("object") << "natural-giver"
                            << "no-such-object"
                            << "from-human"
                            << "object";
    QTest::newRow("task") << "natural-giver"
                          << ""
                          << "sideways"
                          << "task";
  }
  void badConfigurationsNameTheField() {
    QFETCH(QString, scenario);
    QFETCH(QString, object);
    QFETCH(QString, task);
    QFETCH(QString, names);
    Worker w;
    QSignalSpy failed(w.session, &EngineSession::startFailed);
    SessionConfig c = truthConfig(0.0);
    c.scenario = scenario;
    c.object = object;
    c.task = task;
    w.start(c);
    QVERIFY(failed.wait(20000));
    const QString message = failed.first().first().toString();
    QVERIFY2(message.contains(names), qPrintable(message));
    QCOMPARE(w.store.state(), SessionState::Idle);
  }

  void emergencyStopEndsTheEpisode() {
    Worker w;
    QSignalSpy finished(w.session, &EngineSession::episodeFinished);
    w.start(truthConfig(0.0));
    QVERIFY(w.waitState(SessionState::Running, 30000));
    QTest::qWait(200);
    w.session->requestEmergencyStop();
    QVERIFY(finished.wait(20000));
    QCOMPARE(finished.first().at(1).toString(), QString("emergency_stop"));
    SessionUpdate u;
    w.store.take(u);
    QVERIFY(u.outcome);
    QVERIFY(u.outcome->tcp_drift_after_end_m < 0.01);
    bool urgent = false;
    for (const ConsoleEvent& e : u.events)
      urgent = urgent || (e.event.kind == task::EngineEvent::Kind::SafetyTrip &&
                          e.event.priority == task::EngineEvent::Priority::Urgent);
    QVERIFY(urgent);
  }
};

QTEST_MAIN(TestConsoleSession)
#include "test_console_session.moc"
