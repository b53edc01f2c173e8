// From-human's put-down (PutDownPhase) driven with PhaseInputs a test writes: the held object
// goes down slowly for the last part above where its lowest edge meets the place, and that edge
// is where the wrist's moment says the box hangs — a long box gripped at its near face turns in
// the pads, its far end down. Struck at the carry's 2 cm/s the place pushed back 50–72 N
// (population 2026: pop-2026-55, -153, -356, -442, the cracker box and the book, met the place
// 2–4 cm higher than held upright).

#include <QtTest>
#include <cmath>
#include <numbers>
#include <string>

#include "engine/control/arm_model.h"
#include "engine/control/gripper_model.h"
#include "engine/control/wrist_force.h"
#include "engine/task/phase_geometry.h"
#include "engine/task/phases.h"

using namespace handover;

namespace {

constexpr double kG = 9.81;

struct Fixture {
  Fixture() {
    task.kind = task::TaskKind::FromHuman;
    task.object.id = 16;
    task.object.size_m = Eigen::Vector3d(0.16, 0.06, 0.21);  // the cracker box
    task.object.mass_kg = 0.4;
    task.place.id = 1;
    task.place.p_world = Eigen::Vector3d(0.45, 0.55, 0.50);  // the table spot
    // Home: the tool axis along world x (toward the person), the closing axis along y.
    board.T_world_home.linear() =
        Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix();
    board.holding = true;
    phases = task::fromHumanPhases();
  }
  task::Phase& phase(const char* name) {
    for (std::size_t i = 0; i < phases.size(); ++i)
      if (std::string(name) == phases[i].name())
        return phases[i];
    qFatal("no %s phase", name);
  }
  /// The tcp over the place at `z`, the tool turned toward the place as the carry leaves it;
  /// the box hangs tilted by `tilt_rad` (far end down): its weight on the wrist, and its moment
  /// about the sensor 15 cm behind the tcp.
  void hold(double z, double tilt_rad) {
    const double yaw = std::atan2(task.place.p_world.y(), task.place.p_world.x());
    const Eigen::Matrix3d R = task::turnedTool(board.T_world_home.linear(), yaw);
    Eigen::Vector3d ahead = R.col(2);
    ahead.z() = 0.0;
    ahead.normalize();
    const Eigen::Vector3d p_tcp(0.40, 0.49, z);
    arm.T_world_tcp = task::makePose(R, p_tcp);
    arm.T_world_sensor = task::makePose(R, p_tcp - R.col(2) * 0.15);
    const Eigen::Vector3d& size = task.object.size_m;
    const double a = 0.5 * size.x() - gripper.grasp_depth_m;
    const double b = 0.5 * size.z() - gripper.grip_below_top_m;
    const Eigen::Vector3d p_com =
        p_tcp + ahead * (a * std::cos(tilt_rad) - b * std::sin(tilt_rad)) -
        Eigen::Vector3d::UnitZ() * (a * std::sin(tilt_rad) + b * std::cos(tilt_rad));
    const Eigen::Vector3d f(0.0, 0.0, -task.object.mass_kg * kG);
    f_ext.head<3>() = f;
    f_ext.tail<3>() = (p_com - arm.T_world_sensor.translation()).cross(f);
  }
  task::PhaseInputs inputs(double in_phase_s) {
    task::PhaseInputs in;
    in.now_s = 30.0 + in_phase_s;
    in.in_phase_s = in_phase_s;
    in.dt_s = 0.004;
    in.state = &state;
    in.arm = &arm;
    in.target = &target;
    in.skeleton = &skeleton;
    in.f_ext_world = f_ext;
    return in;
  }

  task::EngineSettings settings;
  control::ArmModel model;
  control::GripperModel gripper = control::loadGripperModel(control::defaultGripperModelPath());
  task::WorkcellGeometry workcell;
  task::TaskSpec task;
  task::Blackboard board;
  control::WristForceEstimator force{control::ToolMass{}};
  RobotState state;
  control::ArmData arm;
  Wrench f_ext = Wrench::Zero();
  task::TargetView target;
  std::optional<Skeleton> skeleton;
  task::PhaseContext ctx{settings, model, gripper, workcell, task, board, force};
  task::PhaseList phases;
};

}  // namespace

class TestPutDown : public QObject {
  Q_OBJECT

 private slots:
  /// The geometry: upright, the box's bottom lies below_m under the tcp; tilted 20° its far
  /// bottom edge (14 cm ahead) 3.7 cm lower; the moment of a box hanging so gives its tilt back.
  void theTiltAndTheLowestEdgeFromTheMoment() {
    Fixture f;
    const Eigen::Vector3d& size = f.task.object.size_m;
    QVERIFY(std::abs(task::heldObjectLowestBelowTcp(f.gripper, size, 0.0) - 0.18) < 1e-12);
    const double tilt = 20.0 * std::numbers::pi / 180.0;
    QVERIFY(std::abs(task::heldObjectLowestBelowTcp(f.gripper, size, tilt) -
                     (0.14 * std::sin(tilt) + 0.18 * std::cos(tilt))) < 1e-12);
    f.hold(0.75, tilt);
    Eigen::Vector3d ahead = f.arm.T_world_tcp.linear().col(2);
    ahead.z() = 0.0;
    const std::optional<double> com_ahead =
        task::heldObjectComAhead(f.f_ext, f.arm.T_world_sensor.translation(),
                                 f.arm.T_world_tcp.translation(), ahead.normalized(), 1.0);
    QVERIFY(com_ahead.has_value());
    QVERIFY(std::abs(task::heldObjectTilt(f.gripper, size, *com_ahead) - tilt) < 1e-9);
    // Nothing to measure by without a weight on the wrist.
    QVERIFY(!task::heldObjectComAhead(Wrench::Zero(), f.arm.T_world_sensor.translation(),
                                      f.arm.T_world_tcp.translation(), ahead.normalized(), 1.0));
  }

  /// The tcp 2.5 cm above where the tilted box's far edge meets the table (4.5 cm above where
  /// the upright one would): slow there, at the put-down's slow speed; held upright, still the
  /// descent's speed (the control row). Before: 2 cm/s all the way down, tilted or not.
  void slowNearWhereTheLowestEdgeMeetsThePlace_data() {
    QTest::addColumn<double>("tilt_deg");
    QTest::addColumn<bool>("slow");
    QTest::newRow("tilted 20 deg, far end down") << 20.0 << true;
    QTest::newRow("upright") << 0.0 << false;
  }
  void slowNearWhereTheLowestEdgeMeetsThePlace() {
    QFETCH(double, tilt_deg);
    QFETCH(bool, slow);
    Fixture f;
    const double tilt = tilt_deg * std::numbers::pi / 180.0;
    const double contact_tilted_z =
        f.task.place.p_world.z() + task::heldObjectLowestBelowTcp(f.gripper, f.task.object.size_m,
                                                                  20.0 * std::numbers::pi / 180.0);
    f.hold(contact_tilted_z + 0.5 * f.settings.put_down.slow_zone_m, tilt);
    task::Phase& put_down = f.phase("put-down");
    put_down.onStart(f.ctx, f.inputs(0.0));
    task::PhaseCommand cmd;
    const task::PhaseResult r = put_down.onRunning(f.ctx, f.inputs(0.004), cmd);
    QCOMPARE(int(r.status), int(task::PhaseResult::Status::Running));
    QCOMPARE(int(cmd.motion), int(task::PhaseCommand::Motion::Pose));
    QVERIFY(cmd.expect_contact);
    QCOMPARE(cmd.max_speed_m_s,
             slow ? f.settings.put_down.slow_speed_m_s : f.settings.put_down.speed_m_s);
    QVERIFY(f.settings.put_down.slow_speed_m_s < f.settings.put_down.speed_m_s);
  }

  /// The place takes the load: the first cycle with the vertical force 1 N over its reading in
  /// the air ends the descent (before: it had to last 8 ms, two cycles in which the force on a
  /// rigid place rose by 20 N each at 2 cm/s).
  void theFirstCycleOfContactEndsIt() {
    Fixture f;
    f.hold(0.70, 0.0);
    task::Phase& put_down = f.phase("put-down");
    put_down.onStart(f.ctx, f.inputs(0.0));
    task::PhaseCommand cmd;
    QCOMPARE(int(put_down.onRunning(f.ctx, f.inputs(0.004), cmd).status),
             int(task::PhaseResult::Status::Running));
    f.f_ext(2) += 1.5;  // the place bears 1.5 N of the box's 3.9 N
    cmd = {};
    QCOMPARE(int(put_down.onRunning(f.ctx, f.inputs(0.008), cmd).status),
             int(task::PhaseResult::Status::Success));
  }
};

QTEST_GUILESS_MAIN(TestPutDown)
#include "test_put_down.moc"
