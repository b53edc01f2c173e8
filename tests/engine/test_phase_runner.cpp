// The phase runner: every flow's retry targets are earlier phases of it; every phase entered is
// halted exactly once, whatever ends it; and the engine gives the safe end's first phase its own
// time after a cancel (a still robot ended the stop phase on its first cycle before).

#include <QtTest>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/control/arm_model.h"
#include "engine/task/engine.h"
#include "engine/task/phase_runner.h"
#include "engine/task/phases.h"
#include "scripted_robot.h"
#include "sim/physics/arm_params.h"

using namespace handover;

namespace {

/// What the scripted phases did, in order ("+name" on start, "-name" on halt).
std::vector<std::string> g_trace;

/// A phase that returns `result` on its `after`-th cycle.
class ScriptedPhase final : public task::Phase {
 public:
  ScriptedPhase(const char* name, task::PhaseResult result, int after = 1,
                std::optional<task::PhaseRef> retry = std::nullopt)
      : name_(name), result_(std::move(result)), after_(after), retry_(retry) {}
  const char* name() const override { return name_; }
  double timeout_s(const task::PhaseTimeouts&) const override { return 100.0; }
  void onStart(task::PhaseContext&, const task::PhaseInputs&) override {
    cycles_ = 0;
    g_trace.push_back(std::string("+") + name_);
  }
  task::PhaseResult onRunning(task::PhaseContext&, const task::PhaseInputs&,
                              task::PhaseCommand&) override {
    return ++cycles_ >= after_ ? result_ : task::PhaseResult::running();
  }
  void onHalted(task::PhaseContext&) override { g_trace.push_back(std::string("-") + name_); }
  std::optional<task::PhaseRef> retryTarget() const override { return retry_; }

 private:
  const char* name_;
  task::PhaseResult result_;
  int after_;
  std::optional<task::PhaseRef> retry_;
  int cycles_ = 0;
};

/// Everything a PhaseContext refers to, for a runner driven without an engine.
struct Fixture {
  task::EngineSettings settings;
  control::ArmModel model;
  control::GripperModel gripper;
  task::WorkcellGeometry workcell;
  task::TaskSpec task;
  task::Blackboard board;
  control::WristForceEstimator force{control::ToolMass{}};
  RobotState state;
  control::ArmData arm;
  task::TargetView target;
  std::optional<Skeleton> skeleton;
  task::EpisodeRecord record;
  task::PhaseContext ctx{settings, model, gripper, workcell, task, board, force};

  task::PhaseInputs inputs(double now_s, const task::PhaseRunner& runner) {
    task::PhaseInputs in;
    in.now_s = now_s;
    in.in_phase_s = runner.inPhase(now_s);
    in.dt_s = 0.004;
    in.state = &state;
    in.arm = &arm;
    in.target = &target;
    in.skeleton = &skeleton;
    return in;
  }
  /// Runs cycles until the runner ends the episode or `max_cycles` pass; the ending's failure.
  std::optional<std::string> runToEnd(task::PhaseRunner& runner, int max_cycles = 2000) {
    for (int i = 1; i <= max_cycles; ++i) {
      const task::PhaseInputs in = inputs(0.004 * i, runner);
      task::PhaseCommand cmd;
      task::PhaseResult result = runner.run(ctx, in, cmd);
      if (const auto ending = runner.conclude(std::move(result), ctx, in, record))
        return ending->failure;
    }
    return std::nullopt;
  }
};

/// Each "+x" has exactly one "-x" after it, before the next "+".
bool everyStartHalted(const std::vector<std::string>& trace) {
  std::string open;
  for (const std::string& e : trace) {
    if (e[0] == '+') {
      if (!open.empty())
        return false;
      open = e.substr(1);
    } else {
      if (e.substr(1) != open)
        return false;
      open.clear();
    }
  }
  return open.empty();
}

}  // namespace

class TestPhaseRunner : public QObject {
  Q_OBJECT

 private slots:
  void everyFlowRetriesOnlyToAnEarlierPhase() {
    std::vector<task::PhaseList> flows;
    flows.push_back(task::toHumanPhases());
    flows.push_back(task::fromHumanPhases());
    flows.push_back(task::safeEndPhases());
    int retries = 0;
    for (const task::PhaseList& flow : flows) {
      for (std::size_t i = 0; i < flow.size(); ++i) {
        const auto back = flow[i].retryTarget();
        if (!back)
          continue;
        ++retries;
        QVERIFY2(back->index < i, flow[i].name());
      }
      flow.check();  // throws on a target that is not earlier
    }
    // track-hand, over-palm; track-object, approach, close, wait-release.
    QCOMPARE(retries, 6);
  }

  void aRetryToALaterPhaseIsRefusedWhenTheFlowIsBuilt() {
    task::PhaseList flow;
    flow.add<ScriptedPhase>("a", task::PhaseResult::success());
    flow.add<ScriptedPhase>("b", task::PhaseResult::success(), 1, task::PhaseRef{1});
    QVERIFY_THROWS_EXCEPTION(std::logic_error, flow.check());
  }

  void aRetryForwardEndsSafelyInsteadOfLeavingTheFlow() {
    // A phase that asks to go forward (a mistake check() cannot see: the target is not its
    // declared one) fails into the safe end rather than jumping.
    g_trace.clear();
    Fixture f;
    task::PhaseList flow;
    flow.add<ScriptedPhase>("a", task::PhaseResult::retry(task::PhaseRef{1}, "scripted"));
    flow.add<ScriptedPhase>("b", task::PhaseResult::success());
    task::PhaseRunner runner;
    runner.start(std::move(flow), f.ctx, f.inputs(0.0, runner), f.record);
    QVERIFY(!f.runToEnd(runner, 10));
    QVERIFY(runner.pendingFailure());
    QVERIFY(runner.pendingFailure()->second.find("not earlier") != std::string::npos);
    QCOMPARE(std::count(g_trace.begin(), g_trace.end(), std::string("+b")), 0);
  }

  void everyPhaseEnteredIsHaltedOnce_data() {
    QTest::addColumn<QString>("how");
    QTest::newRow("success") << "success";
    QTest::newRow("retry, then success") << "retry";
    QTest::newRow("failure: the safe end") << "failure";
    QTest::newRow("retries used up") << "no-retries";
    QTest::newRow("halted (link lost)") << "halt";
  }

  void everyPhaseEnteredIsHaltedOnce() {
    QFETCH(QString, how);
    g_trace.clear();
    Fixture f;
    f.settings.max_retries = how == "no-retries" ? 0 : 2;
    task::PhaseList flow;
    const task::PhaseRef a = flow.add<ScriptedPhase>("a", task::PhaseResult::success());
    if (how == "failure")
      flow.add<ScriptedPhase>("b", task::PhaseResult::failed("dropped", "scripted"));
    else if (how == "retry" || how == "no-retries")
      flow.add<ScriptedPhase>("b", task::PhaseResult::retry(a, "scripted"), 1, a);
    else
      flow.add<ScriptedPhase>("b", task::PhaseResult::success(), how == "halt" ? 1000 : 1);
    task::PhaseRunner runner;
    runner.start(std::move(flow), f.ctx, f.inputs(0.0, runner), f.record);

    if (how == "halt") {
      for (int i = 1; i <= 3; ++i) {  // a ends, b runs
        task::PhaseCommand cmd;
        const task::PhaseInputs in = f.inputs(0.004 * i, runner);
        QVERIFY(!runner.conclude(runner.run(f.ctx, in, cmd), f.ctx, in, f.record));
      }
      runner.halt(f.ctx, 0.02, f.record);
      runner.halt(f.ctx, 0.03, f.record);  // a second halt is no second exit
      QCOMPARE(QString::fromStdString(g_trace.back()), QString("-b"));
      QVERIFY(everyStartHalted(g_trace));
      return;
    }
    // The scripted arm never moves, so the safe end's back-away never arrives: run a while.
    const auto ending = f.runToEnd(runner, 500);
    if (how == "success") {
      QVERIFY(ending);
      QCOMPARE(QString::fromStdString(*ending), QString());
    } else {
      QVERIFY(!ending);
      const auto pending = runner.pendingFailure();
      QVERIFY(pending);
      // b's retries used up: b failed with its time-out outcome.
      QCOMPARE(QString::fromStdString(pending->first),
               how == "failure" ? QString("dropped") : QString("timeout"));
      QCOMPARE(int(std::count(g_trace.begin(), g_trace.end(), std::string("+a"))),
               how == "retry" ? 3 : 1);
      // The safe end's own phases were entered and left through the same path.
      const auto& durations = f.record.outcome().phase_durations_s;
      QCOMPARE(QString::fromStdString(durations.back().first), QString("let-go"));
    }
    QVERIFY2(everyStartHalted(g_trace), qPrintable(QString::fromStdString([] {
               std::string s;
               for (const auto& e : g_trace)
                 s += e + " ";
               return s;
             }())));
  }

  void aCancelGivesTheStopPhaseItsOwnTime() {
    // A still robot (the scripted link never moves) cancelled 1 s into raise: the stop phase
    // holds until the arm has been at rest 0.3 s of its own, not of raise's.
    test::EngineOnScriptedRobot robot;
    task::Engine& engine = robot.engine;
    robot.startFromHuman();
    const double dt = robot.settings.control_period_s;
    const auto& durations = engine.outcome().phase_durations_s;
    for (double t = dt; t < 3.0; t += dt) {
      robot.link.state_.stamp_s = t;
      if (std::abs(t - 1.0) < 0.5 * dt)
        engine.cancel();
      engine.update(t);
    }
    QVERIFY(engine.pendingFailure());
    QCOMPARE(QString::fromStdString(engine.pendingFailure()->first), QString("cancelled"));
    const auto stop = std::find_if(durations.begin(), durations.end(),
                                   [](const auto& d) { return d.first == "stop"; });
    QVERIFY(stop != durations.end());
    qInfo("stop phase %.3f s", stop->second);
    QVERIFY(stop->second > 0.29);  // 0.3 s of its own; it was one cycle
  }
};

QTEST_GUILESS_MAIN(TestPhaseRunner)
#include "test_phase_runner.moc"
