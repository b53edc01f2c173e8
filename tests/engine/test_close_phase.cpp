// The close (ClosePhase, both flows) driven with PhaseInputs a test writes: the pads close with
// the grip's force only around the object; stopped wider than it, they are on the hand that
// holds it and open again. A pad on a giver's palm squeezed it with the full 20 N per finger
// (population seed 7 #16: a red cube held in a hand turned aside; 28.8 N on the palm).

#include <QtTest>
#include <optional>
#include <string>

#include "engine/control/arm_model.h"
#include "engine/control/gripper_model.h"
#include "engine/control/wrist_force.h"
#include "engine/task/phases.h"

using namespace handover;

namespace {

struct Fixture {
  explicit Fixture(task::TaskKind kind) {
    task.kind = kind;
    task.object.id = 2;
    task.object.size_m = Eigen::Vector3d(0.05, 0.05, 0.05);  // the red cube
    phases = kind == task::TaskKind::FromHuman ? task::fromHumanPhases() : task::toHumanPhases();
  }
  task::Phase& phase(const char* name) {
    for (std::size_t i = 0; i < phases.size(); ++i)
      if (std::string(name) == phases[i].name())
        return phases[i];
    qFatal("no %s phase", name);
  }
  task::Phase& close() { return phase("close"); }
  task::PhaseInputs inputs(double in_phase_s) {
    task::PhaseInputs in;
    in.now_s = 10.0 + in_phase_s;
    in.in_phase_s = in_phase_s;
    in.dt_s = 0.004;
    in.state = &state;
    in.arm = &arm;
    in.target = &target;
    in.skeleton = &skeleton;
    return in;
  }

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
  task::PhaseContext ctx{settings, model, gripper, workcell, task, board, force};
  task::PhaseList phases;
};

}  // namespace

class TestClosePhase : public QObject {
  Q_OBJECT

 private slots:
  /// Wider than the cube's widest side and a centimetre, 5 N per finger; from there the grip's
  /// 20 N (before: 20 N all the way).
  void theGripsForceOnlyAroundTheObject() {
    Fixture f(task::TaskKind::FromHuman);
    task::Phase& close = f.close();
    close.onStart(f.ctx, f.inputs(0.0));
    f.state.gripper_width_m = 0.09;
    f.state.gripper_force_n = 0.0;
    task::PhaseCommand cmd;
    close.onRunning(f.ctx, f.inputs(0.0), cmd);
    QVERIFY(cmd.gripper.has_value());
    QCOMPARE(cmd.gripper->width_m, 0.0);
    QCOMPARE(cmd.gripper->force_n, f.settings.close_phase.light_force_n);
    f.state.gripper_width_m = 0.055;
    cmd = {};
    close.onRunning(f.ctx, f.inputs(0.004), cmd);
    QCOMPARE(cmd.gripper->force_n, f.settings.grip_force_n);
  }

  /// The pads stalled at 7.6 cm on a 5 cm cube (what pop-7-16's fingers did on the palm): open
  /// within 0.1 s, the grasp raised, back to tracking; never "holding" (before: held, squeezing
  /// the palm for the whole wait-release).
  void stoppedWiderThanTheObjectTheyOpen() {
    Fixture f(task::TaskKind::FromHuman);
    task::Phase& close = f.close();
    close.onStart(f.ctx, f.inputs(0.0));
    f.state.gripper_width_m = 0.0755;
    f.state.gripper_force_n = f.settings.grip_force_n;  // stalled, the motor at its budget
    int cycles = 0;
    task::PhaseResult r;
    task::PhaseCommand cmd;
    for (; cycles < 200; ++cycles) {
      cmd = {};
      r = close.onRunning(f.ctx, f.inputs(0.004 * cycles), cmd);
      if (r.status != task::PhaseResult::Status::Running)
        break;
    }
    QCOMPARE(int(r.status), int(task::PhaseResult::Status::Retry));
    QVERIFY2(cycles * 0.004 <= 0.11, qPrintable(QString::number(cycles)));
    QVERIFY(!f.board.holding);
    QCOMPARE(cmd.gripper->width_m, f.settings.open_width_m);
    QCOMPARE(f.board.grasp_raise_m, f.settings.blocked_grasp_raise_m);
  }

  /// From-human's wait-release with the object slipped out of the pads (they closed to a
  /// fist while the giver still held it): back to tracking, nothing held (before: the empty
  /// gripper probed on until the phase timed out, pop-2026-307/-387/-451). With the object
  /// still between the pads it goes on waiting.
  void anObjectSlippedOutOfTheFingersIsGraspedAnew_data() {
    QTest::addColumn<double>("width_m");
    QTest::addColumn<bool>("retries");
    QTest::newRow("fist") << 0.0 << true;
    // pop-2026-411: the cube slipped out, the pads on the 2.8 cm palm at 2.5 cm and 20 N a
    // finger until the scenario ended (38.2 N on the hand). Before: waited on, squeezing it.
    QTest::newRow("on the palm beside the slipped cube") << 0.025 << true;
    QTest::newRow("on the 5 cm cube") << 0.049 << false;
  }
  void anObjectSlippedOutOfTheFingersIsGraspedAnew() {
    QFETCH(double, width_m);
    QFETCH(bool, retries);
    Fixture f(task::TaskKind::FromHuman);
    f.board.holding = true;
    f.board.human_holds_too = true;
    task::Phase& wait = f.phase("wait-release");
    wait.onStart(f.ctx, f.inputs(0.0));
    f.state.gripper_width_m = width_m;
    f.state.gripper_force_n = width_m > 0.0 ? f.settings.grip_force_n : 0.0;
    task::PhaseResult r;
    task::PhaseCommand cmd;
    for (int i = 0; i < 50 && r.status == task::PhaseResult::Status::Running; ++i) {
      cmd = {};
      r = wait.onRunning(f.ctx, f.inputs(0.004 * i), cmd);
    }
    if (!retries) {
      QCOMPARE(int(r.status), int(task::PhaseResult::Status::Running));
      QVERIFY(f.board.holding);
      return;
    }
    QCOMPARE(int(r.status), int(task::PhaseResult::Status::Retry));
    QVERIFY(r.retry_to.has_value());
    QCOMPARE(QString(f.phases[r.retry_to->index].name()), QString("track-object"));
    QVERIFY(!f.board.holding);
    // Nothing squeezes on: the pads open (or were shut on nothing).
    QVERIFY(width_m == 0.0 || (cmd.gripper && cmd.gripper->width_m > width_m));
  }

  /// On the table (to-human's close has no retry) the same stop fails without holding.
  void onTheTableTheyFailInstead() {
    Fixture f(task::TaskKind::ToHuman);
    task::Phase& close = f.close();
    close.onStart(f.ctx, f.inputs(0.0));
    f.state.gripper_width_m = 0.08;
    f.state.gripper_force_n = f.settings.close_phase.light_force_n;
    task::PhaseResult r;
    for (int i = 0; i < 200 && r.status == task::PhaseResult::Status::Running; ++i) {
      task::PhaseCommand cmd;
      r = close.onRunning(f.ctx, f.inputs(0.004 * i), cmd);
    }
    QCOMPARE(int(r.status), int(task::PhaseResult::Status::Failure));
    QVERIFY(!f.board.holding);
  }

  /// Around the cube the close is as before: settled 0.4 s, pressing, held.
  void aroundTheObjectItHolds() {
    Fixture f(task::TaskKind::FromHuman);
    task::Phase& close = f.close();
    close.onStart(f.ctx, f.inputs(0.0));
    f.state.gripper_width_m = 0.0502;
    f.state.gripper_force_n = f.settings.grip_force_n;
    int cycles = 0;
    task::PhaseResult r;
    for (; cycles < 200; ++cycles) {
      task::PhaseCommand cmd;
      r = close.onRunning(f.ctx, f.inputs(0.004 * cycles), cmd);
      if (r.status != task::PhaseResult::Status::Running)
        break;
    }
    QCOMPARE(int(r.status), int(task::PhaseResult::Status::Success));
    QVERIFY(f.board.holding);
    QVERIFY(cycles * 0.004 >= f.settings.close_phase.settle_s - 1e-9);
  }

  /// Pressing at 4.4 cm on the 5 cm rigid cube (pop-2026-411, truth: the pads on the 2.8 cm
  /// palm under it): they squeeze the hand, not the cube; open, the grasp raised, back to
  /// tracking, never "holding" (before: held, 20 N a finger on the palm for the 20 s
  /// wait-release, 42.6 N on the hand).
  void stoppedNarrowerThanTheObjectTheyOpen() {
    Fixture f(task::TaskKind::FromHuman);
    task::Phase& close = f.close();
    close.onStart(f.ctx, f.inputs(0.0));
    f.state.gripper_width_m = 0.044;
    f.state.gripper_force_n = f.settings.grip_force_n;
    task::PhaseResult r;
    task::PhaseCommand cmd;
    for (int i = 0; i < 200 && r.status == task::PhaseResult::Status::Running; ++i) {
      cmd = {};
      r = close.onRunning(f.ctx, f.inputs(0.004 * i), cmd);
    }
    QCOMPARE(int(r.status), int(task::PhaseResult::Status::Retry));
    QVERIFY(!f.board.holding);
    QCOMPARE(cmd.gripper->width_m, f.settings.open_width_m);
    QCOMPARE(f.board.grasp_raise_m, f.settings.blocked_grasp_raise_m);
  }

  /// The pill bottle (4.5 cm, round) with the pads stopped at 3.96 cm, pressing: what
  /// pop-2026-213's pads did with nothing but the bottle between them (the simulator's
  /// contacts: both fingers on the bottle, none on the hand) — held. Before: taken for the
  /// hand under it, opened four times, `dropped`. At the palm's 2.8 cm (the control row) they
  /// still open.
  void aRoundObjectStopsNarrowerOnItsOwn_data() {
    QTest::addColumn<double>("width_m");
    QTest::addColumn<bool>("holds");
    QTest::newRow("on the bottle, 5.4 mm under its diameter") << 0.0396 << true;
    QTest::newRow("on the palm under it") << 0.028 << false;
  }
  void aRoundObjectStopsNarrowerOnItsOwn() {
    QFETCH(double, width_m);
    QFETCH(bool, holds);
    Fixture f(task::TaskKind::FromHuman);
    f.task.object.id = 11;
    f.task.object.shape = "cylinder";
    f.task.object.size_m = Eigen::Vector3d(0.045, 0.045, 0.09);  // the white pill bottle
    task::Phase& close = f.close();
    close.onStart(f.ctx, f.inputs(0.0));
    f.state.gripper_width_m = width_m;
    f.state.gripper_force_n = f.settings.grip_force_n;
    task::PhaseResult r;
    for (int i = 0; i < 200 && r.status == task::PhaseResult::Status::Running; ++i) {
      task::PhaseCommand cmd;
      r = close.onRunning(f.ctx, f.inputs(0.004 * i), cmd);
    }
    QCOMPARE(int(r.status),
             int(holds ? task::PhaseResult::Status::Success : task::PhaseResult::Status::Retry));
    QCOMPARE(f.board.holding, holds);
  }

  /// Back in tracking after a close that failed, the pads still at the cube in the giver's
  /// hand (the target 2 cm ahead, unseen below the Kinect's range): straight back along the
  /// tool axis to the tracking distance, a retreat, the fingers opened only clear of the
  /// cube's widest side. Before: the fingers opened all the way (the palm-side one swept into
  /// the palm beside the object) and the tool held still in the hand's way (pop-2026-120,
  /// -414: 40 N and 24 N on the wrist within 0.5 s). Tracking from its distance (the control
  /// row) opens them fully, as before.
  void backInTrackingFromTheObjectItBacksOffFirst_data() {
    QTest::addColumn<double>("target_ahead_m");
    QTest::addColumn<bool>("target_lost");
    QTest::addColumn<bool>("backs_off");
    QTest::newRow("at the cube, after a failed close") << 0.02 << false << true;
    QTest::newRow("at the tracking distance") << 0.42 << false << false;
    // From a wait-release whose object slipped out (pop-2026-81): perception reported nothing
    // since the approach; the grasp point the pads went to (Blackboard::p_world_grasp) says
    // they are at the object. Before: opened all the way where they stood, the palm-side
    // finger into the giver's palm, 20.8 N on it and 25.1 N on the wrist (SF_force).
    QTest::newRow("at the cube, the target lost") << 0.02 << true << true;
    QTest::newRow("at the tracking distance, the target lost") << 0.42 << true << false;
  }
  void backInTrackingFromTheObjectItBacksOffFirst() {
    QFETCH(double, target_ahead_m);
    QFETCH(bool, target_lost);
    QFETCH(bool, backs_off);
    Fixture f(task::TaskKind::FromHuman);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
    f.board.T_world_home.linear() = R;
    f.arm.T_world_tcp.linear() = R;
    f.arm.T_world_tcp.translation() = Eigen::Vector3d(0.75, 0.0, 0.90);
    f.target.stamp_s = 9.0;
    f.target.tracked = false;
    f.target.seen = false;
    f.target.p_world = f.arm.T_world_tcp.translation() + R.col(2) * target_ahead_m;
    if (target_lost) {
      f.board.p_world_grasp = f.target.p_world;
      f.target = {};  // nothing perceived: no stamp, no point
    }
    task::Phase& track = f.phase("track-object");
    track.onStart(f.ctx, f.inputs(0.0));
    task::PhaseCommand cmd;
    const task::PhaseResult r = track.onRunning(f.ctx, f.inputs(0.004), cmd);
    QCOMPARE(int(r.status), int(task::PhaseResult::Status::Running));
    QVERIFY(cmd.gripper.has_value());
    if (!backs_off) {
      QCOMPARE(cmd.gripper->width_m, f.settings.open_width_m);
      QVERIFY(!cmd.retreat);
      return;
    }
    QVERIFY(cmd.gripper->width_m <= 0.05 + f.settings.close_phase.wider_than_object_m + 1e-12);
    QCOMPARE(int(cmd.motion), int(task::PhaseCommand::Motion::Pose));
    QVERIFY(cmd.retreat);
    const Eigen::Vector3d back = cmd.T_world_goal.translation() - f.arm.T_world_tcp.translation();
    QVERIFY(back.dot(R.col(2)) < -0.3);                             // back along the tool axis…
    QVERIFY((back - back.dot(R.col(2)) * R.col(2)).norm() < 1e-9);  // …and only along it
    const Eigen::Vector3d p_object = target_lost ? f.board.p_world_grasp : f.target.p_world;
    QVERIFY((p_object - cmd.T_world_goal.translation()).norm() >= f.settings.tracking_standoff_m);
  }
};

QTEST_GUILESS_MAIN(TestClosePhase)
#include "test_close_phase.moc"
