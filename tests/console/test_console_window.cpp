// The console's window, offscreen, on the embedded simulation: it builds, runs a whole handover
// with every phase in the strip in order, shows the engine's values, stops the robot on Abort
// and on the emergency stop, answers its shortcuts, keeps its layout, and tells the operator
// what was wrong instead of crashing. Screenshots of the tracking, interaction and done states
// are written under the build's test-artefacts/console/.

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QLineEdit>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <functional>
#include <map>

#include "engine/task/phases.h"
#include "gui/app/console_options.h"
#include "gui/app/main_window.h"
#include "gui/widgets/camera_pane.h"
#include "gui/widgets/log_pane.h"
#include "gui/widgets/parameters_pane.h"
#include "gui/widgets/phase_strip.h"
#include "gui/widgets/task_panel.h"

using namespace handover;
using namespace handover::console;

namespace {

QStringList phaseNames(const task::PhaseList& phases) {
  QStringList names;
  for (const auto& p : phases)
    names << QString::fromLatin1(p->name());
  return names;
}

/// Fast, deterministic runs: ground-truth perception, as fast as the CPU allows.
ConsoleOptions fastOptions(const QString& scenario) {
  ConsoleOptions o;
  o.config.scenario = scenario;
  o.scenario_given = true;
  o.config.perception = runner::PerceptionMode::Truth;
  o.perception_given = true;
  o.config.speed = 0.0;
  o.speed_given = true;
  o.config.overview_hz = 2.0;
  return o;
}

/// Spins the event loop (the window's refresh timer runs) until `done` or the time-out.
bool waitFor(const std::function<bool()>& done, int timeout_ms) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > timeout_ms)
      return false;
    QTest::qWait(10);
  }
  return true;
}

QString artefactDir() {
  const QString dir = QStringLiteral(HANDOVER_ARTEFACT_DIR "/console");
  QDir().mkpath(dir);
  return dir;
}

}  // namespace

class TestConsoleWindow : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  QString settingsFile(const QString& name) const { return dir_.filePath(name + ".ini"); }

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void buildsWithEveryPane() {
    QSettings settings(settingsFile("build"), QSettings::IniFormat);
    MainWindow w(fastOptions("natural-giver"), settings);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    for (const char* name : {"TaskDock", "ConnectionDock", "ParametersDock", "TrackingErrorDock",
                             "ForceDock", "LogDock"})
      QVERIFY2(w.findChild<QDockWidget*>(name), name);
    for (int i = 0; i < kPaneCount; ++i)
      QVERIFY(w.cameraPane(static_cast<Pane>(i)));
    QVERIFY(w.emergencyStopAction()->isEnabled());
    QVERIFY(w.emergencyStopAction()->isVisible());
    QCOMPARE(w.sessionState(), SessionState::Idle);
    // Both flows are on the strip before anything runs.
    QCOMPARE(w.phaseStrip()->phases(PhaseStrip::Flow::FromHuman),
             phaseNames(task::fromHumanPhases()));
    QCOMPARE(w.phaseStrip()->phases(PhaseStrip::Flow::ToHuman), phaseNames(task::toHumanPhases()));
  }

  void wholeHandoverShowsEveryPhaseInOrder() {
    QSettings settings(settingsFile("whole"), QSettings::IniFormat);
    MainWindow w(fastOptions("natural-giver"), settings);
    w.resize(1600, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy ended(&w, &MainWindow::episodeEnded);
    w.startTask();
    QVERIFY(waitFor([&] { return w.sessionState() == SessionState::Running; }, 20000));

    // Screenshots of the three states the issue names, when the window is in them.
    const QString out = artefactDir();
    bool shot_tracking = false, shot_interaction = false;
    QVERIFY(waitFor(
        [&] {
          const QString phase = w.phaseStrip()->currentPhase();
          if (!shot_tracking && phase == "track-object") {
            QTest::qWait(300);
            shot_tracking = w.grab().save(out + "/tracking.png");
          }
          if (!shot_interaction && phase == "wait-release")
            shot_interaction = w.grab().save(out + "/interaction.png");
          return !ended.isEmpty();
        },
        240000));
    QVERIFY(shot_tracking);
    QVERIFY(shot_interaction);
    w.refresh();
    QVERIFY(w.grab().save(out + "/done.png"));

    QVERIFY(w.lastOutcome());
    QVERIFY2(w.lastOutcome()->success, w.lastOutcome()->detail.c_str());
    QCOMPARE(ended.first().first().toBool(), true);
    // Every phase of the from-human flow, in the engine's order, each once (no retry here).
    QCOMPARE(w.phaseStrip()->history(), phaseNames(task::fromHumanPhases()));
    // The parameter panel shows the engine's last values: the final phase, the gripper open.
    QCOMPARE(w.parametersPane()->valueText("phase"), QString("done"));
    // The camera panes got frames; the log has the announcements.
    for (int i = 0; i < kPaneCount; ++i)
      QVERIFY2(w.cameraPane(static_cast<Pane>(i))->framesPerSecond() > 0.0,
               qPrintable(QString::number(i)));
    QVERIFY(w.logPane()->rowCount() > 10);
    QVERIFY(!w.phaseStrip()->bannerText().isEmpty());
    // The robot said its announcements (synthesised; no sound card here, so played nowhere).
    QVERIFY(w.voice().samplesSynthesized() > 0);
  }

  void muteAndLanguageReachTheVoice() {
    QSettings settings(settingsFile("voice"), QSettings::IniFormat);
    ConsoleOptions o = fastOptions("natural-giver");
    o.lang = "de";
    {
      MainWindow w(o, settings);
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      QCOMPARE(w.voice().settings().language, QString("de"));
      QVERIFY(!w.voice().settings().muted);
      QTest::keyClick(&w, Qt::Key_M, Qt::ControlModifier);
      QVERIFY(w.muteAction()->isChecked());
      QVERIFY(w.voice().settings().muted);
      w.close();  // saves
    }
    // Muted and German are remembered; --mute alone mutes too.
    o.lang.clear();
    MainWindow w(o, settings);
    QCOMPARE(w.voice().settings().language, QString("de"));
    QVERIFY(w.voice().settings().muted);
    QVERIFY(w.muteAction()->isChecked());
  }

  void parametersShowTheSnapshot() {
    QSettings settings(settingsFile("params"), QSettings::IniFormat);
    MainWindow w(fastOptions("natural-giver"), settings);
    ParameterSnapshot p;
    p.phase = "track-object";
    p.p_world_target_m = Eigen::Vector3d(0.5, -0.1, 0.8);
    p.vision_status = "object_segmented";
    p.zone = 2;
    p.sf_body = true;
    p.gripper_width_m = 0.085;
    w.store().setParameters(p);
    w.refresh();
    QCOMPARE(w.parametersPane()->valueText("phase"), QString("track-object"));
    QVERIFY2(w.parametersPane()->valueText("target_world").contains("500.0"),
             qPrintable(w.parametersPane()->valueText("target_world")));
    QVERIFY(w.parametersPane()->valueText("vision_status").contains("object_segmented"));
    QVERIFY(w.parametersPane()->valueText("zone").contains("2"));
    QVERIFY(w.parametersPane()->valueText("sf_body").contains("1"));
    QVERIFY(w.parametersPane()->valueText("grip_width").contains("85.0"));
  }

  void abortStopsTheRobotMidTask_data() {
    QTest::addColumn<bool>("emergency");
    QTest::newRow("abort") << false;
    QTest::newRow("emergency stop") << true;
  }
  void abortStopsTheRobotMidTask() {
    QFETCH(bool, emergency);
    QSettings settings(settingsFile(emergency ? "estop" : "abort"), QSettings::IniFormat);
    MainWindow w(fastOptions("natural-giver"), settings);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy ended(&w, &MainWindow::episodeEnded);
    w.startTask();
    QVERIFY(waitFor([&] { return w.phaseStrip()->currentPhase() == "approach"; }, 120000));
    if (emergency)
      QTest::keyClick(&w, Qt::Key_Escape);  // the shortcut, as the operator would
    else
      w.abortTask();
    QVERIFY(waitFor([&] { return !ended.isEmpty(); }, 60000));
    QVERIFY(w.lastOutcome());
    QVERIFY(!w.lastOutcome()->success);
    QCOMPARE(QString::fromStdString(w.lastOutcome()->failure),
             emergency ? QString("emergency_stop") : QString("cancelled"));
    // The robot stands still once it ended: braking included, its tcp moves < 1 cm while the
    // world settles.
    QVERIFY2(w.lastOutcome()->tcp_drift_after_end_m < 0.01,
             qPrintable(QString::number(w.lastOutcome()->tcp_drift_after_end_m)));
    // The engine said so: the log has its trip or cancel, and no phase ran after the stop.
    bool reported = false;
    for (int r = 0; r < w.logPane()->visibleRowCount(); ++r)
      reported = reported || w.logPane()
                                 ->visibleText(r, LogModel::Text)
                                 .contains(emergency ? "emergency_stop" : "cancelled");
    QVERIFY(reported);
    if (emergency)
      QCOMPARE(w.phaseStrip()->history().last(), QString("approach"));
  }

  void shortcutsWork() {
    QSettings settings(settingsFile("keys"), QSettings::IniFormat);
    MainWindow w(fastOptions("natural-giver"), settings);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    // The task's choice from the keyboard: Ctrl+1 to the human, Ctrl+2 from the human,
    // Ctrl+F to the object search.
    QTest::keyClick(&w, Qt::Key_1, Qt::ControlModifier);
    QCOMPARE(w.taskPanel()->choice().task, QString("to-human"));
    QTest::keyClick(&w, Qt::Key_2, Qt::ControlModifier);
    QCOMPARE(w.taskPanel()->choice().task, QString("from-human"));
    QTest::keyClick(&w, Qt::Key_F, Qt::ControlModifier);
    QVERIFY(w.taskPanel()->filterField()->hasFocus());
    w.setFocus();
    QTest::keyClick(&w, Qt::Key_F5);  // start
    QVERIFY(waitFor([&] { return w.sessionState() == SessionState::Running; }, 20000));
    QTest::keyClick(&w, Qt::Key_F6);  // pause
    QVERIFY(waitFor([&] { return w.sessionState() == SessionState::Paused; }, 5000));
    // Paused: the simulation's clock stands still.
    w.refresh();
    QTest::qWait(200);
    w.refresh();
    const QString t0 = w.parametersPane()->valueText("time");
    QTest::qWait(300);
    w.refresh();
    QCOMPARE(w.parametersPane()->valueText("time"), t0);
    QTest::keyClick(&w, Qt::Key_F6);  // resume
    QVERIFY(waitFor([&] { return w.sessionState() == SessionState::Running; }, 5000));
    QTest::keyClick(&w, Qt::Key_F8);  // abort
    QVERIFY(waitFor([&] { return w.sessionState() == SessionState::Finished; }, 60000));
    QCOMPARE(QString::fromStdString(w.lastOutcome()->failure), QString("cancelled"));
  }

  void layoutRoundTripsThroughSettings() {
    const QString file = settingsFile("layout");
    QSize saved_size;
    std::map<QString, Qt::DockWidgetArea> saved_areas;
    {
      QSettings settings(file, QSettings::IniFormat);
      MainWindow w(fastOptions("natural-giver"), settings);
      w.resize(1400, 900);
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      w.findChild<QDockWidget*>("LogDock")->hide();
      w.findChild<QDockWidget*>("ParametersDock")->setFloating(true);
      TaskChoice choice;
      choice.task = "to-human";
      choice.object = "juice-box";
      w.taskPanel()->select(choice);
      w.close();
      saved_size = w.size();
      for (QDockWidget* d : w.findChildren<QDockWidget*>())
        saved_areas[d->objectName()] = w.dockWidgetArea(d);
    }
    QSettings settings(file, QSettings::IniFormat);
    ConsoleOptions o = fastOptions("natural-giver");
    o.scenario_given = false;
    MainWindow w(o, settings);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(!w.findChild<QDockWidget*>("LogDock")->isVisible());
    QVERIFY(w.findChild<QDockWidget*>("ParametersDock")->isFloating());
    QCOMPARE(w.size(), saved_size);
    for (QDockWidget* d : w.findChildren<QDockWidget*>())
      QCOMPARE(w.dockWidgetArea(d), saved_areas.at(d->objectName()));
    QCOMPARE(w.taskPanel()->choice().task, QString("to-human"));
    QCOMPARE(w.taskPanel()->choice().object, QString("juice-box"));
  }

  void operatorMistakesGetAMessage() {
    QSettings settings(settingsFile("mistakes"), QSettings::IniFormat);
    {
      // An unknown object from the command line.
      ConsoleOptions o = fastOptions("natural-giver");
      o.config.object = "no-such-thing";
      o.task_given = true;
      MainWindow w(o, settings);
      QVERIFY2(w.operatorMessage().contains("no-such-thing"), qPrintable(w.operatorMessage()));
    }
    {
      // A scenario file that does not parse.
      const QString bad = dir_.filePath("broken.json");
      QFile f(bad);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("{ \"name\": \"broken\", ");
      f.close();
      ConsoleOptions o = fastOptions(bad);
      MainWindow w(o, settings);
      QSignalSpy rejected(&w, &MainWindow::startRejected);
      w.startTask();
      QVERIFY(rejected.wait(20000));
      QVERIFY2(w.operatorMessage().contains("scenario"), qPrintable(w.operatorMessage()));
      QCOMPARE(w.sessionState(), SessionState::Idle);
    }
    {
      // Starting while running.
      MainWindow w(fastOptions("natural-giver"), settings);
      w.startTask();
      QVERIFY(waitFor([&] { return w.sessionState() == SessionState::Running; }, 20000));
      QSignalSpy rejected(&w, &MainWindow::startRejected);
      w.startTask();
      QCOMPARE(rejected.count(), 1);
      QVERIFY(w.operatorMessage().contains("already running"));
      w.emergencyStop();
      QVERIFY(waitFor([&] { return w.sessionState() == SessionState::Finished; }, 20000));
    }
  }

  void autostartRunsAWholeHandoverFromTheCommandLine() {
    // The binary as the operator starts it: --autostart runs the task at once, the window
    // quits when it ends (exit 0 on success) and leaves its screenshot.
    const QString png = artefactDir() + "/autostart.png";
    QFile::remove(png);
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(QStringLiteral(HANDOVER_BIN_DIR "/handover-console"),
            {"--scenario", "natural-giver", "--perception", "truth", "--speed", "0", "--autostart",
             "--quit-when-done", "--mute", "--settings", settingsFile("autostart"), "--screenshot",
             png});
    QVERIFY(p.waitForFinished(240000));
    QVERIFY2(p.exitCode() == 0, p.readAll().constData());
    QImage shot(png);
    QVERIFY(!shot.isNull());
    QVERIFY(shot.width() >= 800);
    // A bad object on the command line: refused with a message, exit 2, no crash.
    QProcess bad;
    bad.setProcessChannelMode(QProcess::MergedChannels);
    bad.start(QStringLiteral(HANDOVER_BIN_DIR "/handover-console"),
              {"--object", "no-such-thing", "--task", "to-human", "--perception", "truth",
               "--autostart", "--quit-when-done", "--settings", settingsFile("autostart-bad")});
    QVERIFY(bad.waitForFinished(60000));
    QCOMPARE(bad.exitStatus(), QProcess::NormalExit);
    QCOMPARE(bad.exitCode(), 2);
    QVERIFY(bad.readAll().contains("no-such-thing"));
  }

  void optionsNameWhatIsWrong() {
    const auto parse = [](QStringList args) {
      args.prepend("handover-console");
      return parseConsoleOptions(args);
    };
    ParsedOptions ok = parse({"--scenario", "sudden-jump", "--task", "to-human", "--object", "3",
                              "--seed", "7", "--autostart", "--lang", "de", "--mute",
                              "--screenshot", "x.png", "--quit-after", "2.5"});
    QVERIFY(ok.options);
    QCOMPARE(ok.options->config.scenario, QString("sudden-jump"));
    QCOMPARE(ok.options->config.task, QString("to-human"));
    QCOMPARE(ok.options->config.object, QString("3"));
    QCOMPARE(*ok.options->config.seed, std::uint64_t{7});
    QVERIFY(ok.options->autostart && ok.options->mute);
    QCOMPARE(ok.options->lang, QString("de"));
    QCOMPARE(*ok.options->quit_after_s, 2.5);
    for (const auto& [args, names] :
         std::vector<std::pair<QStringList, QString>>{{{"--task", "sideways"}, "--task"},
                                                      {{"--seed", "-3"}, "--seed"},
                                                      {{"--lang", "xx"}, "--lang"},
                                                      {{"--quit-after", "soon"}, "--quit-after"},
                                                      {{"--screenshot", "a.jpg"}, "--screenshot"},
                                                      {{"--frobnicate"}, "frobnicate"}}) {
      const ParsedOptions bad = parse(args);
      QVERIFY(!bad.options);
      QCOMPARE(bad.exit_code, 2);
      QVERIFY2(bad.message.contains(names), qPrintable(bad.message));
    }
  }
};

QTEST_MAIN(TestConsoleWindow)
#include "test_console_window.moc"
