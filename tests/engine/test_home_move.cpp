// To-human's way home after the handover, on a kinematic arm (the commanded joint speeds
// integrated exactly; no simulator): the shipped arm model, the engine's command pipeline and
// its safety monitors, the flow's own "home" phase.
//  - population 2026 (truth): 22 to-human draws timed out at home (15 s) after the person had
//    the object. The handover leaves the wrist turned toward the hand (a left hand, or one held
//    aside: J4 wound to ~256°, near its 270° limit); the Cartesian line home then crosses the
//    wrist singularity J5 = 0, where the damped inverse crawls (σ_min < 0.01 for 9–15 s of the
//    15). The home move goes in joints, to where the episode started.

#include <QtTest>
#include <cmath>
#include <optional>
#include <string>

#include "engine/control/arm_model.h"
#include "engine/control/gripper_model.h"
#include "engine/control/wrist_force.h"
#include "engine/perception/perception.h"
#include "engine/robot/robot_link.h"
#include "engine/task/command_pipeline.h"
#include "engine/task/episode_record.h"
#include "engine/task/phases.h"
#include "engine/task/target_estimator.h"
#include "engine/task/workcell.h"
#include "kinematic_link.h"
#include "sees_nothing.h"

using namespace handover;

namespace {

constexpr double kDeg = M_PI / 180.0;

using test::KinematicLink;
using test::SeesNothing;

struct HomeRun {
  bool arrived = false;
  double took_s = 0.0;
  double max_tcp_speed_m_s = 0.0;
  double max_joint_error_rad = 0.0;  ///< |q − q_home|∞ at the end.
  int stops = 0;
};

/// Runs the to-human flow's "home" phase from the joints `q_start_deg` for its timeout.
HomeRun runHome(const Vector6d& q_start_deg) {
  const control::ArmModel model = control::loadArmModel(control::defaultArmModelPath());
  const control::GripperModel gripper =
      control::loadGripperModel(control::defaultGripperModelPath());
  const task::WorkcellGeometry workcell = task::loadWorkcell().geometry;
  const task::EngineSettings settings;
  task::TaskSpec spec;
  spec.kind = task::TaskKind::ToHuman;
  task::Blackboard board;
  control::WristForceEstimator force{control::ToolMass{}};
  task::PhaseContext ctx{settings, model, gripper, workcell, spec, board, force};

  control::ArmData arm;
  control::computeTcpJacobian(model, arm, model.home_q);
  board.T_world_home = arm.T_world_tcp;  // as Engine::start sets them
  board.q_home = model.home_q;

  KinematicLink link;
  link.state.q = q_start_deg * kDeg;
  link.state.gripper_width_m = settings.open_width_m;
  SeesNothing perception;
  task::TargetEstimator estimator(perception, model, settings);
  task::CommandPipeline pipeline(link, model, settings);
  pipeline.reset();
  task::EpisodeRecord record;

  task::PhaseList phases = task::toHumanPhases();
  task::Phase* home = nullptr;
  for (std::size_t i = 0; i < phases.size(); ++i)
    if (std::string(phases[i].name()) == "home")
      home = &phases[i];
  if (!home)
    qFatal("to-human has no home phase");

  const double dt = settings.control_period_s;
  const double timeout = home->timeout_s(settings.timeouts);
  std::optional<Skeleton> skeleton;
  HomeRun r;
  for (double t = 0.0; t <= timeout; t += dt) {
    link.state.stamp_s = t;
    control::computeTcpJacobian(model, arm, link.state.q);
    link.state.T_world_tcp = arm.T_world_tcp;
    pipeline.observe(true, link.state);
    pipeline.safetyInputs().percept_stamp_s = t;  // frames arrive; they show nobody
    task::PhaseInputs in;
    in.now_s = t;
    in.in_phase_s = t;
    in.dt_s = dt;
    in.state = &link.state;
    in.arm = &arm;
    in.target = &estimator.target();
    in.skeleton = &skeleton;
    if (t == 0.0)
      home->onStart(ctx, in);
    task::PhaseCommand cmd;
    const task::PhaseResult result = home->onRunning(ctx, in, cmd);
    if (result.status == task::PhaseResult::Status::Success) {
      r.arrived = true;
      r.took_s = t;
      break;
    }
    pipeline.execute(cmd, in, estimator, board, home->name(), record);
    const Vector6d qd =
        link.last.kind == MotionCommand::Kind::JointVelocity ? link.last.qd : Vector6d::Zero();
    r.max_tcp_speed_m_s = std::max(r.max_tcp_speed_m_s, (arm.J_world_tcp * qd).head<3>().norm());
    link.state.q += qd * dt;
    link.state.qd = qd;
  }
  r.max_joint_error_rad = (link.state.q - model.home_q).cwiseAbs().maxCoeff();
  r.stops = link.stops;
  return r;
}

}  // namespace

class TestHomeMove : public QObject {
  Q_OBJECT

 private slots:
  void homeFromWhereHandoversLeaveTheWrist_data() {
    QTest::addColumn<Vector6d>("q_start_deg");
    // pop-2026-63 after back-off (left hand, 0.12–0.35 m aside): J4 wound to 256°.
    QTest::newRow("left hand aside, J4 near its limit")
        << (Vector6d() << -32.8, 8.7, 73.9, 255.8, -36.7, -253.8).finished();
    // The same tool pose with the wrist the other way (J4 − 180°, −J5, J6 + 180°).
    QTest::newRow("left hand aside, wrist flipped")
        << (Vector6d() << -32.8, 8.7, 73.9, 75.8, 36.7, -73.8).finished();
    // Right in front at the height of home's tool axis, J5 near 0 (the wrist singular).
    QTest::newRow("straight ahead, wrist straight")
        << (Vector6d() << 0.0, 20.0, 85.0, 0.0, 2.0, 0.0).finished();
  }
  /// Home is reached within the phase's timeout, at joints where the episode started (the
  /// wrist unwound for the next one), and never faster than the transport speed at the tcp.
  void homeFromWhereHandoversLeaveTheWrist() {
    QFETCH(Vector6d, q_start_deg);
    const HomeRun r = runHome(q_start_deg);
    const task::EngineSettings settings;
    QVERIFY2(r.arrived, "home not reached within its timeout");
    QVERIFY2(r.max_joint_error_rad < 2.0 * kDeg, "at the home pose but not at home's joints");
    QVERIFY(r.max_tcp_speed_m_s <= settings.transport_speed_m_s * 1.02);
    QCOMPARE(r.stops, 0);
  }
};

QTEST_GUILESS_MAIN(TestHomeMove)
#include "test_home_move.moc"
