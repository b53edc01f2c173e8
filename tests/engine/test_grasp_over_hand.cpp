// From the human, a short object held by its lower part (the giver's hand beside it, its upper
// edge 6 cm above the object's bottom): the level tool's body, 4 cm under the tool axis right
// behind the pads, met the hand's edge before the pads reached the object's middle (population
// 2026: the pill bottle, cups, mug, spice jar; grasp errors of -2 to -5.5 cm along the tool axis,
// a round object squeezed out). The approach now pitches the tool down over the hand; the lift
// keeps that pitch, so the object stays upright. A tall object is still grasped level.

#include <QtTest>
#include <algorithm>
#include <optional>
#include <string>

#include "engine/control/arm_model.h"
#include "engine/control/gripper_model.h"
#include "engine/control/wrist_force.h"
#include "engine/task/phases.h"

using namespace handover;

namespace {

struct Fixture {
  /// An object `size_m` held with its near face at x = 0.75 m, its bottom at `bottom_z_m`; the
  /// body tracker's hand (the middle of the palm) beside it, 1.8 cm above its bottom (the hand's
  /// upper edge, half a hand's breadth higher, 6 cm above it).
  Fixture(const Eigen::Vector3d& size_m, double bottom_z_m)
      : model(control::loadArmModel(control::defaultArmModelPath())),
        gripper(control::loadGripperModel(control::defaultGripperModelPath())) {
    task.kind = task::TaskKind::FromHuman;
    task.object.id = 11;
    task.object.size_m = size_m;
    phases = task::fromHumanPhases();
    control::forwardKinematics(model, arm, model.home_q);
    board.T_world_home = arm.T_world_tcp;
    board.q_home = model.home_q;
    near_face_x_m = 0.75;
    top_z_m = bottom_z_m + size_m.z();
    hand_top_z_m = bottom_z_m + 0.06;
    // Where perception puts the grasp point: the near face, 3 cm under the top.
    target.seen = true;
    target.tracked = true;
    target.speed_scale = 1.0;
    target.stamp_s = 9.9;
    target.p_world = Eigen::Vector3d(near_face_x_m, 0.0, top_z_m - gripper.grip_below_top_m);
    target.p_world_mean = target.p_world;
    target.p_world_skeleton_hand =
        Eigen::Vector3d(near_face_x_m + 0.5 * size_m.x(), 0.5 * size_m.y() + 0.014,
                        hand_top_z_m - settings.giver_hand_half_breadth_m);
    // Tracking, 0.4 m in front of the grasp point.
    arm.T_world_tcp.translation() = target.p_world - Eigen::Vector3d(0.40, 0.0, 0.0);
    state.gripper_width_m = 0.10;
  }
  task::Phase& phase(const char* name) {
    for (std::size_t i = 0; i < phases.size(); ++i)
      if (std::string(name) == phases[i].name())
        return phases[i];
    qFatal("no %s phase", name);
  }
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
  /// The approach's goal: where the tcp closes.
  Eigen::Isometry3d approachGoal() {
    task::Phase& approach = phase("approach");
    approach.onStart(ctx, inputs(0.0));
    task::PhaseCommand cmd;
    approach.onRunning(ctx, inputs(0.004), cmd);
    return cmd.T_world_goal;
  }
  /// The lowest point of the gripper at `T_world_tcp`: the pads' lower tips or the body's lower
  /// front edge (the body's front face half a pad behind the tcp, its underside
  /// body_below_axis_m under the tool axis; the tool's x points down at home).
  double lowestZ(const Eigen::Isometry3d& T_world_tcp) const {
    const Eigen::Vector3d axis = T_world_tcp.linear().col(2);
    const Eigen::Vector3d down = T_world_tcp.linear().col(0);
    const Eigen::Vector3d& p = T_world_tcp.translation();
    const double half_pad = 0.5 * gripper.pad_length_m;
    const Eigen::Vector3d pad_tip = p + axis * half_pad + down * (0.5 * gripper.pad_depth_m);
    const Eigen::Vector3d pad_back = p - axis * half_pad + down * (0.5 * gripper.pad_depth_m);
    const Eigen::Vector3d body = p - axis * half_pad + down * gripper.body_below_axis_m;
    return std::min({pad_tip.z(), pad_back.z(), body.z()});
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
  double near_face_x_m = 0.0;
  double top_z_m = 0.0;
  double hand_top_z_m = 0.0;
};

}  // namespace

class TestGraspOverHand : public QObject {
  Q_OBJECT

 private slots:
  /// The white pill bottle (4.5 cm across, 9 cm tall), held at chest height: the gripper stays
  /// above the hand's edge at the grasp, the pads go the grasp depth past the near face and
  /// below the top (before: level, the body 2.6 cm into the hand's edge).
  void aShortObjectIsGraspedPitchedOverTheHand() {
    Fixture f(Eigen::Vector3d(0.045, 0.045, 0.09), 0.80);
    const Eigen::Isometry3d goal = f.approachGoal();
    QVERIFY2(f.lowestZ(goal) > f.hand_top_z_m,
             qPrintable(QString("lowest %1 m, the hand's edge at %2 m")
                            .arg(f.lowestZ(goal))
                            .arg(f.hand_top_z_m)));
    QVERIFY(goal.linear().col(2).z() < -0.1);  // pitched down
    const Eigen::Vector3d level_axis = f.board.T_world_home.linear().col(2);
    QVERIFY((goal.translation() - f.target.p_world).dot(level_axis) >=
            f.gripper.grasp_depth_m - 1e-3);
    QVERIFY(goal.translation().z() < f.top_z_m);
    // The lift out of the hand keeps the pitch: the object stays upright in the fingers.
    task::Phase& lift = f.phase("lift");
    lift.onStart(f.ctx, f.inputs(0.0));
    task::PhaseCommand cmd;
    lift.onRunning(f.ctx, f.inputs(0.004), cmd);
    QVERIFY(cmd.T_world_goal.linear().isApprox(goal.linear(), 1e-9));
  }

  /// A tall object (20 cm) leaves the level tool room over the hand: grasped level, as before.
  void aTallObjectIsGraspedLevel() {
    Fixture f(Eigen::Vector3d(0.065, 0.065, 0.20), 0.85);
    const Eigen::Isometry3d goal = f.approachGoal();
    QVERIFY(goal.linear().isApprox(f.board.T_world_home.linear(), 1e-9));
    QVERIFY(f.lowestZ(goal) > f.hand_top_z_m);
  }

  /// Held so high that the pitched wrist would leave the arm's stretch: level (the pitched
  /// lift stalled at full stretch).
  void outOfStretchStaysLevel() {
    Fixture f(Eigen::Vector3d(0.045, 0.045, 0.09), 1.25);
    const Eigen::Isometry3d goal = f.approachGoal();
    QVERIFY(goal.linear().isApprox(f.board.T_world_home.linear(), 1e-9));
  }
};

QTEST_GUILESS_MAIN(TestGraspOverHand)
#include "test_grasp_over_hand.moc"
