// To-human's wrist on the way to the person, on a kinematic arm (the commanded joint speeds
// integrated exactly; no simulator): the shipped arm model, the engine's command pipeline and
// its safety monitors, the flow's own "to-human" phase, then a move to a hand held aside.
//  - population 2026 (truth): 20 to-human draws stalled against J4's limit (270°), the servo
//    singular, until they timed out (over-palm, track-hand). The pick leaves the wrist on the
//    branch with J4 ~185° (it crosses J5 = 0 at the table: J4 40° -> 174° in pop-2026-63); from
//    there a left hand or a hand held aside needs J4 ~255–267°, where the weighted least norm
//    freezes J4 (~75° on the other branch). to-human first turns the wrist to the branch with J4
//    near 0, in joints, far from the person.

#include <QtTest>
#include <algorithm>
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
#include "engine/task/phases_common.h"
#include "engine/task/target_estimator.h"
#include "engine/task/workcell.h"
#include "kinematic_link.h"
#include "sees_nothing.h"

using namespace handover;

namespace {

constexpr double kDeg = M_PI / 180.0;

using test::KinematicLink;
using test::SeesNothing;

Eigen::Isometry3d g_hand_pose = Eigen::Isometry3d::Identity();
Eigen::Isometry3d handPose(const task::PhaseContext&, const task::PhaseInputs&) {
  return g_hand_pose;
}

/// Angle between the world's up and where the tool has turned the held object's up since R0.
double tiltRad(const Eigen::Matrix3d& R0, const Eigen::Matrix3d& R) {
  const Eigen::Vector3d up = R * R0.transpose() * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(up.z(), -1.0, 1.0));
}

struct Run {
  bool at_waypoint = false;
  Vector6d q_at_waypoint = Vector6d::Zero();
  double max_tilt_rad = 0.0;  ///< Of the held object, over to-human.
  bool at_hand = false;
  Vector6d q_end = Vector6d::Zero();
  int stops = 0;
};

/// Runs `phase` from link's joints until it succeeds or times out; true if it succeeded.
bool runPhase(task::Phase& phase, task::PhaseContext& ctx, const control::ArmModel& model,
              KinematicLink& link, task::CommandPipeline& pipeline,
              task::TargetEstimator& estimator, task::Blackboard& board,
              task::EpisodeRecord& record, double* max_tilt_rad) {
  const double dt = ctx.settings.control_period_s;
  const double timeout = phase.timeout_s(ctx.settings.timeouts);
  control::ArmData arm;
  control::computeTcpJacobian(model, arm, link.state.q);
  const Eigen::Matrix3d R0 = arm.T_world_tcp.linear();
  std::optional<Skeleton> skeleton;
  for (double t = 0.0; t <= timeout; t += dt) {
    link.state.stamp_s = t;
    control::computeTcpJacobian(model, arm, link.state.q);
    link.state.T_world_tcp = arm.T_world_tcp;
    if (max_tilt_rad)
      *max_tilt_rad = std::max(*max_tilt_rad, tiltRad(R0, arm.T_world_tcp.linear()));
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
      phase.onStart(ctx, in);
    task::PhaseCommand cmd;
    if (phase.onRunning(ctx, in, cmd).status == task::PhaseResult::Status::Success)
      return true;
    pipeline.execute(cmd, in, estimator, board, phase.name(), record);
    const Vector6d qd =
        link.last.kind == MotionCommand::Kind::JointVelocity ? link.last.qd : Vector6d::Zero();
    link.state.q += qd * dt;
    link.state.qd = qd;
  }
  return false;
}

/// From `q_lifted_deg` (the joints at the lift's end, holding the object), the flow's
/// "to-human" phase, then a move at the handover's speed to the tcp pose of `q_hand_deg`.
Run runToHand(const Vector6d& q_lifted_deg, const Vector6d& q_hand_deg) {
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
  board.holding = true;
  control::computeTcpJacobian(model, arm, q_hand_deg * kDeg);
  g_hand_pose = arm.T_world_tcp;

  KinematicLink link;
  link.state.q = q_lifted_deg * kDeg;
  link.state.gripper_width_m = 0.05;
  SeesNothing perception;
  task::TargetEstimator estimator(perception, model, settings);
  task::CommandPipeline pipeline(link, model, settings);
  pipeline.reset();
  task::EpisodeRecord record;

  task::PhaseList phases = task::toHumanPhases();
  task::Phase* to_human = nullptr;
  for (std::size_t i = 0; i < phases.size(); ++i)
    if (std::string(phases[i].name()) == "to-human")
      to_human = &phases[i];
  if (!to_human)
    qFatal("to-human has no to-human phase");

  Run r;
  r.at_waypoint =
      runPhase(*to_human, ctx, model, link, pipeline, estimator, board, record, &r.max_tilt_rad);
  r.q_at_waypoint = link.state.q;
  // The handover's approach: a move at the tracking speed toward the hand, tool at home's
  // orientation, as over-palm's last stretch goes.
  task::MovePhase to_hand("over-palm", nullptr, &handPose,
                          &task::EngineSettings::transport_speed_m_s);
  r.at_hand = runPhase(to_hand, ctx, model, link, pipeline, estimator, board, record, nullptr);
  r.q_end = link.state.q;
  r.stops = link.stops;
  return r;
}

}  // namespace

class TestWristBranch : public QObject {
  Q_OBJECT

 private slots:
  /// The other wrist solution is the same flange pose, J4 and J6 turned half a turn toward the
  /// middle of their range.
  void otherWristSolutionIsTheSamePose() {
    const control::ArmModel model = control::loadArmModel(control::defaultArmModelPath());
    const Vector6d q = (Vector6d() << 38.8, 8.3, 77.6, 189.4, -8.2, -189.2).finished() * kDeg;
    const std::optional<Vector6d> other = control::otherWristSolution(model, q);
    QVERIFY(other);
    control::ArmData a;
    control::ArmData b;
    control::forwardKinematics(model, a, q);
    control::forwardKinematics(model, b, *other);
    QVERIFY((a.T_world_tcp.matrix() - b.T_world_tcp.matrix()).cwiseAbs().maxCoeff() < 1e-9);
    QVERIFY(std::abs((*other)(3)) < 10.0 * kDeg);
    QVERIFY(std::abs((*other)(5)) < 10.0 * kDeg);
    QVERIFY(std::abs((*other)(4) + q(4)) < 5.0 * kDeg);
  }

  void toAHandAside_data() {
    QTest::addColumn<Vector6d>("q_lifted_deg");
    QTest::addColumn<Vector6d>("q_hand_deg");
    // pop-2026-63's joints at the lift's end (every draw of the population lifts from there,
    // J4 185–189°, J5 −8…−23°), and where pop-2026-133 (a left hand 0.3 m aside) and
    // pop-2026-75 stalled against J4's limit, singular, until the scenario ended.
    const Vector6d lifted = (Vector6d() << 38.8, 8.3, 77.6, 189.4, -8.2, -189.2).finished();
    QTest::newRow("pop-2026-133, far aside")
        << lifted << (Vector6d() << -77.5, 5.2, 83.9, 266.7, -80.0, -267.0).finished();
    QTest::newRow("pop-2026-75")
        << lifted << (Vector6d() << -28.7, -7.6, 97.8, 265.0, -31.0, -265.2).finished();
    // pop-2026-63's handover (it reached it, J4 256°).
    QTest::newRow("pop-2026-63")
        << lifted << (Vector6d() << -25.9, 24.9, 60.5, 256.9, -29.2, -255.9).finished();
  }
  /// to-human ends at its waypoint with J4 near the middle of its range, the held object
  /// never tilted past MoveSettings::wrist_turn_max_tilt_rad; the hand is then reached with J4
  /// clear of its limit.
  void toAHandAside() {
    QFETCH(Vector6d, q_lifted_deg);
    QFETCH(Vector6d, q_hand_deg);
    const Run r = runToHand(q_lifted_deg, q_hand_deg);
    const task::EngineSettings settings;
    qInfo("waypoint %d J4 %.1f deg, tilt %.1f deg; hand %d, J4 %.1f deg", r.at_waypoint,
          r.q_at_waypoint(3) / kDeg, r.max_tilt_rad / kDeg, r.at_hand, r.q_end(3) / kDeg);
    QVERIFY2(r.at_waypoint, "to-human's waypoint not reached within its timeout");
    QVERIFY2(std::abs(r.q_at_waypoint(3)) < 90.0 * kDeg, "the wrist on the branch J4 ~180");
    QVERIFY(r.max_tilt_rad <= settings.move.wrist_turn_max_tilt_rad + 1e-3);
    QVERIFY2(r.at_hand, "the hand's pose not reached within the timeout");
    QVERIFY(std::abs(r.q_end(3)) < 250.0 * kDeg);
    QCOMPARE(r.stops, 0);
  }
};

QTEST_GUILESS_MAIN(TestWristBranch)
#include "test_wrist_branch.moc"
