// To-human's phases on their own, driven with PhaseInputs a test writes (no robot, no
// simulator): what they command near the person.
//  - wait-take complies with what the person does to the object, not with the object's own
//    weight: yielding to the raw wrist reading drove the robot down onto an open palm that never
//    closes (never-grasps: 43.7 N on the person's forearm in vision, 19 N in truth); the reading
//    in the air is taken where nothing touches, and over-palm and onto-palm stop where the object
//    meets the person (pop-1801-5: a cracker box pressed on a low forearm with 21–34 N).
//  - the table pick does not go to an object a hand is at or over (pointing: the hand that had
//    pointed at the cube struck the gripper waiting beside it with 32 N on its way to the
//    hold-out point over the cube).

#include <QtTest>
#include <optional>
#include <string>

#include "engine/control/arm_model.h"
#include "engine/control/gripper_model.h"
#include "engine/control/wrist_force.h"
#include "engine/task/phases.h"

using namespace handover;

namespace {

/// The wrist's reading with the object held in the air (holdObjectInTheAir).
const Eigen::Vector3d kInTheAir(0.8, 0.0, -3.9);
/// The receiver's palm as vision tracks it.
const Eigen::Vector3d kPalm(0.65, 0.15, 0.80);

/// Everything a PhaseContext refers to, and inputs for one cycle.
struct Fixture {
  Fixture() {
    // Home faces the person: the tool axis (z) along world +x, toward them.
    Eigen::Matrix3d R;
    R.col(0) = Eigen::Vector3d(0, 0, -1);
    R.col(1) = Eigen::Vector3d(0, 1, 0);
    R.col(2) = Eigen::Vector3d(1, 0, 0);
    board.T_world_home.linear() = R;
    arm.T_world_tcp.linear() = R;
    arm.T_world_tcp.translation() = Eigen::Vector3d(0.55, 0.10, 1.00);
    task.kind = task::TaskKind::ToHuman;
    task.object.id = 2;
    task.object.size_m = Eigen::Vector3d(0.05, 0.05, 0.05);
    workcell.lift_from_table_m = 0.33;
  }
  task::Phase& phase(const std::string& name) {
    for (std::size_t i = 0; i < phases.size(); ++i)
      if (name == phases[i].name())
        return phases[i];
    qFatal("no phase %s", name.c_str());
  }
  task::PhaseInputs inputs(double in_phase_s) {
    task::PhaseInputs in;
    in.now_s = 10.0 + in_phase_s;
    in.in_phase_s = in_phase_s;
    in.dt_s = 0.004;
    in.state = &state;
    in.arm = &arm;
    in.f_ext_world.head<3>() = f_world;
    in.target = &target;
    in.skeleton = &skeleton;
    return in;
  }
  /// The object held in the air: the wrist reads its weight (3.9 N down) and the sensor's
  /// drift (0.8 N toward the person); over a palm tracked at kPalm when `over_palm`.
  void holdObjectInTheAir(bool over_palm = false) {
    board.holding = true;
    f_world = kInTheAir;
    if (over_palm)
      target.p_world_mean = kPalm;
  }
  /// A tracked person whose right hand is at p_right, the left hand far from everything.
  void personWithRightHandAt(const Eigen::Vector3d& p_right) {
    Skeleton s;
    s.tracked = true;
    s.confidence = 1.0;
    s.p_world_torso = Eigen::Vector3d(1.1, 0.0, 0.95);
    s.left.p_world_hand = Eigen::Vector3d(0.90, 0.20, 0.55);
    s.left.hand_confidence = 1.0;
    s.right.p_world_hand = p_right;
    s.right.hand_confidence = 1.0;
    skeleton = s;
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
  Eigen::Vector3d f_world = Eigen::Vector3d::Zero();
  task::PhaseContext ctx{settings, model, gripper, workcell, task, board, force};
  task::PhaseList phases = task::toHumanPhases();
};

/// The red cube on the table at the pointing scenario's spot.
const Eigen::Vector3d kCube(0.62, 0.50, 0.525);

}  // namespace

class TestToHumanPhases : public QObject {
  Q_OBJECT

 private slots:
  /// The object's weight (4 N down) and the sensor's drift (0.8 N toward the person) are in the
  /// wrist's reading from before the palm is touched: wait-take does not move on them. Before,
  /// it went down and toward the person at (|f| − dead band) / D = 1.6 cm/s for as long as the
  /// open palm gave way.
  void waitTakeDoesNotPressTheObjectsWeightOntoThePalm() {
    Fixture f;
    f.holdObjectInTheAir();
    f.phase("over-palm").onStart(f.ctx, f.inputs(0.0));  // at the tracking distance
    f.phase("onto-palm").onStart(f.ctx, f.inputs(0.0));
    task::Phase& wait = f.phase("wait-take");
    wait.onStart(f.ctx, f.inputs(0.0));
    for (int i = 0; i < 500; ++i) {  // 2 s, the palm bearing nothing more
      task::PhaseCommand cmd;
      const task::PhaseResult r = wait.onRunning(f.ctx, f.inputs(0.004 * i), cmd);
      QCOMPARE(int(r.status), int(task::PhaseResult::Status::Running));
      QCOMPARE(int(cmd.motion), int(task::PhaseCommand::Motion::Twist));
      QVERIFY2(
          cmd.twist_world.head<3>().norm() < 1e-12,
          qPrintable(QString("cycle %1: %2 m/s").arg(i).arg(cmd.twist_world.head<3>().norm())));
    }
  }

  /// What the person does to the object is complied with: the palm lifting it by 4 N moves the
  /// robot up, away from the palm (before, the palm's push only cancelled the weight: 0.9 N, in
  /// the dead band, nothing moved).
  void waitTakeYieldsToThePalmsPush() {
    Fixture f;
    f.holdObjectInTheAir();
    f.phase("over-palm").onStart(f.ctx, f.inputs(0.0));
    f.phase("onto-palm").onStart(f.ctx, f.inputs(0.0));
    task::Phase& wait = f.phase("wait-take");
    wait.onStart(f.ctx, f.inputs(0.0));
    f.f_world.z() += 4.0;
    task::PhaseCommand cmd;
    for (int i = 0; i < 100; ++i) {
      cmd = {};
      wait.onRunning(f.ctx, f.inputs(0.004 * i), cmd);
    }
    QVERIFY2(cmd.twist_world.z() > 0.01, qPrintable(QString::number(cmd.twist_world.z())));
    QVERIFY(std::abs(cmd.twist_world.x()) < 1e-12);
  }

  /// The pull that lets go: 5 N along the home tool axis for 0.1 s, at once — not after the
  /// 0.5 s on the palm that the tap waits for: held back that long, a strong pull that began
  /// as the object came over the palm reached SF_force's 25 N first (pop-2026-210, 32 N).
  void waitTakeStillLetsGoOnThePull() {
    Fixture f;
    f.holdObjectInTheAir();
    f.phase("over-palm").onStart(f.ctx, f.inputs(0.0));
    f.phase("onto-palm").onStart(f.ctx, f.inputs(0.0));
    task::Phase& wait = f.phase("wait-take");
    wait.onStart(f.ctx, f.inputs(0.0));
    f.f_world.x() += 6.0;
    int cycles = 0;
    for (; cycles < 500; ++cycles) {
      task::PhaseCommand cmd;
      if (wait.onRunning(f.ctx, f.inputs(0.004 * cycles), cmd).status ==
          task::PhaseResult::Status::Success)
        break;
    }
    QVERIFY2(cycles * 0.004 >= 0.1 && cycles * 0.004 < 0.15, qPrintable(QString::number(cycles)));
  }

  /// A weak pull (3 N, under release_pull_n's 5 N) that has drawn the object 2.5 cm toward the
  /// person lets go: against a compliant robot the taking arm's own stiffness takes up a weak
  /// pull as the hand moves, and 6–10 N pulls all timed out. The travel alone (no pull left) or
  /// the pull alone (not drawn in) does not.
  void waitTakeLetsGoWhenAWeakPullDrawsTheObjectIn_data() {
    QTest::addColumn<double>("pull_n");
    QTest::addColumn<double>("drawn_m");
    QTest::addColumn<bool>("released");
    QTest::newRow("weak pull, drawn in") << 3.0 << 0.025 << true;
    QTest::newRow("weak pull, not drawn") << 3.0 << 0.0 << false;
    QTest::newRow("drawn, no pull") << 0.0 << 0.025 << false;
    QTest::newRow("weak pull, drawn 1 cm") << 3.0 << 0.01 << false;
  }
  void waitTakeLetsGoWhenAWeakPullDrawsTheObjectIn() {
    QFETCH(double, pull_n);
    QFETCH(double, drawn_m);
    QFETCH(bool, released);
    Fixture f;
    f.holdObjectInTheAir();
    f.phase("over-palm").onStart(f.ctx, f.inputs(0.0));
    f.phase("onto-palm").onStart(f.ctx, f.inputs(0.0));
    task::Phase& wait = f.phase("wait-take");
    wait.onStart(f.ctx, f.inputs(0.0));
    f.f_world.x() += pull_n;
    // The person has drawn the tcp along the tool axis (toward them) by drawn_m.
    f.arm.T_world_tcp.translation() += f.board.T_world_home.linear().col(2) * drawn_m;
    bool done = false;
    for (int i = 0; i < 500 && !done; ++i) {  // 2 s
      task::PhaseCommand cmd;
      done = wait.onRunning(f.ctx, f.inputs(0.004 * i), cmd).status ==
             task::PhaseResult::Status::Success;
    }
    QCOMPARE(done, released);
  }

  /// The reading in the air is the one over-palm starts with, at the tracking distance: an
  /// object already pressing on the person when onto-palm starts (a forearm behind a low palm,
  /// 9 N up) is not taken for the free object, and wait-take then yields to that push. Taken at
  /// onto-palm's start, the push was "zero" and the free object was driven back into the person.
  void theReadingInTheAirIsTakenWhereNothingTouches() {
    Fixture f;
    f.holdObjectInTheAir();
    f.phase("over-palm").onStart(f.ctx, f.inputs(0.0));
    f.f_world = Eigen::Vector3d(-4.2, 5.2, 5.1);  // the forearm presses on the object
    f.phase("onto-palm").onStart(f.ctx, f.inputs(0.0));
    task::Phase& wait = f.phase("wait-take");
    wait.onStart(f.ctx, f.inputs(0.0));
    task::PhaseCommand cmd;
    for (int i = 0; i < 100; ++i) {
      cmd = {};
      wait.onRunning(f.ctx, f.inputs(0.004 * i), cmd);
    }
    // Away from the push (−x: toward the robot; up), not still.
    QVERIFY2(cmd.twist_world.x() < -0.01 && cmd.twist_world.z() > 0.01,
             qPrintable(QString("%1 %2").arg(cmd.twist_world.x()).arg(cmd.twist_world.z())));
    // Free of it again: the robot comes to rest, it is not driven back toward the person.
    f.f_world = kInTheAir;
    for (int i = 100; i < 300; ++i) {
      cmd = {};
      wait.onRunning(f.ctx, f.inputs(0.004 * i), cmd);
    }
    QVERIFY2(cmd.twist_world.head<3>().norm() < 1e-6,
             qPrintable(QString::number(cmd.twist_world.head<3>().norm())));
  }

  /// Over the palm and onto it, the object meeting the person anywhere — here pushed back toward
  /// the robot by 6 N, not up from a palm nor along a pull — ends the move within 40 ms, still.
  /// Before, over-palm went on to its goal (until SF_force's 25 N on the wrist) and onto-palm
  /// down to its lowest point.
  void overAndOntoThePalmStopWhereTheObjectMeetsThePerson() {
    for (const char* name : {"over-palm", "onto-palm"}) {
      Fixture f;
      f.holdObjectInTheAir(/*over_palm=*/true);
      f.phase("over-palm").onStart(f.ctx, f.inputs(0.0));
      task::Phase& phase = f.phase(name);
      if (std::string(name) != "over-palm")
        phase.onStart(f.ctx, f.inputs(0.0));
      task::PhaseCommand cmd;
      QCOMPARE(int(phase.onRunning(f.ctx, f.inputs(0.0), cmd).status),
               int(task::PhaseResult::Status::Running));
      f.f_world.x() -= 6.0;
      int cycles = 1;
      task::PhaseResult r;
      for (; cycles < 100; ++cycles) {
        cmd = {};
        r = phase.onRunning(f.ctx, f.inputs(0.004 * cycles), cmd);
        if (r.status != task::PhaseResult::Status::Running)
          break;
      }
      QVERIFY2(r.status == task::PhaseResult::Status::Success, name);
      QVERIFY2(cycles * 0.004 < 0.04, qPrintable(QString("%1: %2 cycles").arg(name).arg(cycles)));
      QCOMPARE(int(cmd.motion), int(task::PhaseCommand::Motion::Hold));
    }
  }

  /// Over the palm the camera is blind (the held object hides the palm); the body tracker still
  /// sees the hand. Once neither does (the hand went behind the back), the approach holds
  /// still and, after lost_hold_s, tracks again: it never moves on toward a hand nobody sees
  /// (before, it went on to the frozen point and opened the gripper there).
  void overPalmHoldsWhenNobodySeesTheHand() {
    Fixture f;
    f.board.holding = true;
    f.target.p_world_mean = kPalm;
    f.target.p_world_skeleton_hand = kPalm;
    task::Phase& phase = f.phase("over-palm");
    phase.onStart(f.ctx, f.inputs(0.0));
    task::PhaseCommand cmd;
    // Blind camera, the body tracker on the hand: on toward it.
    f.target.seen = false;
    QCOMPARE(int(phase.onRunning(f.ctx, f.inputs(0.004), cmd).status),
             int(task::PhaseResult::Status::Running));
    QCOMPARE(int(cmd.motion), int(task::PhaseCommand::Motion::Pose));
    // The hand hidden from both: hold, then back to tracking.
    f.target.p_world_skeleton_hand.reset();
    task::PhaseResult r;
    double t = 0.004;
    for (; t < 3.0; t += 0.004) {
      cmd = {};
      r = phase.onRunning(f.ctx, f.inputs(t), cmd);
      if (r.status != task::PhaseResult::Status::Running)
        break;
      QCOMPARE(int(cmd.motion), int(task::PhaseCommand::Motion::Hold));
    }
    QCOMPARE(int(r.status), int(task::PhaseResult::Status::Retry));
    QVERIFY(r.retry_to && std::string(f.phases[r.retry_to->index].name()) == "track-hand");
    QVERIFY2(t > f.settings.lost_hold_s && t < f.settings.lost_hold_s + 0.05,
             qPrintable(QString::number(t)));
  }

  /// Over-palm ended on the object meeting the person: onto-palm ends at its first cycle, still,
  /// and wait-take's compliance takes over. Before, onto-palm started its own 30 ms watch and
  /// went on down meanwhile, into what already pressed on the object (pop-2026-146, truth: the
  /// wrist 24 → 28 N, 27.5 N on the person's hand).
  void ontoPalmDoesNotPushOnWhereOverPalmMetThePerson() {
    Fixture f;
    f.holdObjectInTheAir(/*over_palm=*/true);
    task::Phase& over = f.phase("over-palm");
    over.onStart(f.ctx, f.inputs(0.0));
    task::PhaseCommand cmd;
    over.onRunning(f.ctx, f.inputs(0.0), cmd);
    f.f_world.x() -= 8.0;  // the object meets the person's hand
    task::PhaseResult r;
    for (int i = 1; i < 100; ++i) {
      cmd = {};
      r = over.onRunning(f.ctx, f.inputs(0.004 * i), cmd);
      if (r.status != task::PhaseResult::Status::Running)
        break;
    }
    QCOMPARE(int(r.status), int(task::PhaseResult::Status::Success));
    task::Phase& onto = f.phase("onto-palm");
    onto.onStart(f.ctx, f.inputs(0.0));
    cmd = {};
    r = onto.onRunning(f.ctx, f.inputs(0.0), cmd);
    QCOMPARE(int(r.status), int(task::PhaseResult::Status::Success));
    QCOMPARE(int(cmd.motion), int(task::PhaseCommand::Motion::Hold));
    // Over-palm that reached its goal without a contact leaves onto-palm its descent.
    Fixture g;
    g.holdObjectInTheAir(/*over_palm=*/true);
    g.phase("over-palm").onStart(g.ctx, g.inputs(0.0));
    task::Phase& descent = g.phase("onto-palm");
    descent.onStart(g.ctx, g.inputs(0.0));
    cmd = {};
    QCOMPARE(int(descent.onRunning(g.ctx, g.inputs(0.0), cmd).status),
             int(task::PhaseResult::Status::Running));
    QCOMPARE(int(cmd.motion), int(task::PhaseCommand::Motion::Pose));
  }

  /// A push on the object of more than twice the contact threshold (12 N over the reading in
  /// the air) ends over-palm in the cycle it is read, still: against the person's torso the
  /// force rises 5 → 25 N within the 30 ms the threshold must be held (pop-2026-22: the tea tin
  /// met the chest of a person holding the hand against it; SF_force tripped first, 35.7 N).
  void aStrongContactStopsOverPalmAtOnce() {
    Fixture f;
    f.holdObjectInTheAir(/*over_palm=*/true);
    task::Phase& over = f.phase("over-palm");
    over.onStart(f.ctx, f.inputs(0.0));
    task::PhaseCommand cmd;
    QCOMPARE(int(over.onRunning(f.ctx, f.inputs(0.0), cmd).status),
             int(task::PhaseResult::Status::Running));
    f.f_world.x() -= 12.0;
    cmd = {};
    QCOMPARE(int(over.onRunning(f.ctx, f.inputs(0.004), cmd).status),
             int(task::PhaseResult::Status::Success));
    QCOMPARE(int(cmd.motion), int(task::PhaseCommand::Motion::Hold));
  }

  /// Within the handover zone about its goal over-palm goes no faster than the contact speed
  /// (0.05 m/s, as sent), farther at the approach speed: there the separation monitor no longer
  /// slows it for the person's body, and at 0.10 m/s the held object met the chest or forearm of a
  /// person whose hand was held against the body with 27–36 N (pop-2026-22, -94, -146, truth).
  void overPalmSlowsWhereTheObjectCanMeetThePerson() {
    Fixture f;
    f.board.holding = true;
    f.target.p_world_mean = kPalm;
    f.target.seen = true;
    task::Phase& over = f.phase("over-palm");
    over.onStart(f.ctx, f.inputs(0.0));
    task::PhaseCommand cmd;
    over.onRunning(f.ctx, f.inputs(0.0), cmd);
    const Eigen::Vector3d p_goal = cmd.T_world_goal.translation();
    const double zone_m = f.settings.safety.handover_zone_radius_m;
    for (const double back_m : {0.5 * zone_m, zone_m + 0.15}) {
      f.arm.T_world_tcp.translation() = p_goal - Eigen::Vector3d(back_m, 0.0, 0.0);
      over.onStart(f.ctx, f.inputs(0.0));
      cmd = {};
      QCOMPARE(int(over.onRunning(f.ctx, f.inputs(0.004), cmd).status),
               int(task::PhaseResult::Status::Running));
      QCOMPARE(int(cmd.motion), int(task::PhaseCommand::Motion::Pose));
      // The approach speed, which the separation monitor scales; in the zone a cap on the speed
      // as sent, after that scale, so the two slowings do not multiply.
      QVERIFY(std::abs(cmd.max_speed_m_s - f.settings.approach_speed_m_s) < 1e-12);
      if (back_m < zone_m)
        QVERIFY2(cmd.max_sent_speed_m_s && std::abs(*cmd.max_sent_speed_m_s -
                                                    f.settings.over_palm_zone_speed_m_s) < 1e-12,
                 qPrintable(QString("%1 m back").arg(back_m)));
      else
        QVERIFY(!cmd.max_sent_speed_m_s);
    }
    QVERIFY(f.settings.over_palm_zone_speed_m_s < f.settings.approach_speed_m_s);
  }

  /// The hand that pointed at the cube (the pointing scenario's, 0.2 m from it) holds the pick
  /// still at the view; so does the hand then held out over the cube (0.22 m above it: in the
  /// lift's way). Once the hand is away for 0.5 s the pick goes on.
  void pickWaitsWhileAHandIsAtTheObject() {
    Fixture f;
    f.target.p_world_mean = kCube;
    f.personWithRightHandAt(Eigen::Vector3d(0.82, 0.50, 0.60));  // pointing
    task::Phase& over = f.phase("over-object");
    over.onStart(f.ctx, f.inputs(0.0));
    double t = 0.0;
    bool all_running = true;  // and all with perception kept on the object
    auto step = [&]() {
      task::PhaseCommand cmd;
      const task::PhaseResult r = over.onRunning(f.ctx, f.inputs(t), cmd);
      t += 0.004;
      all_running = all_running && r.status == task::PhaseResult::Status::Running &&
                    cmd.perception.goal == perception::Goal::SurfaceObject;
      return cmd.motion;
    };
    for (int i = 0; i < 250; ++i)
      QCOMPARE(int(step()), int(task::PhaseCommand::Motion::Hold));
    f.personWithRightHandAt(Eigen::Vector3d(0.61, 0.41, 0.75));  // held out over the cube
    for (int i = 0; i < 250; ++i)
      QCOMPARE(int(step()), int(task::PhaseCommand::Motion::Hold));
    f.personWithRightHandAt(kPalm);  // held out to the robot
    int held = 0;
    while (step() == task::PhaseCommand::Motion::Hold && held < 1000)
      ++held;
    QVERIFY2(held * 0.004 >= 0.49 && held * 0.004 <= 0.51, qPrintable(QString::number(held)));
    QCOMPARE(int(step()), int(task::PhaseCommand::Motion::Pose));
    QVERIFY(all_running);
  }

  /// The table pick never puts the gripper body into the table: on the 5 cm cube the grip
  /// 3 cm below its top put the tcp 2 cm over the table and the body's underside (4 cm below
  /// the axis) 2 cm into it — 480 N, the wrist sensor saturated, every to-human red-cube pick of
  /// population 2026 ended safety_force.
  void thePickKeepsTheGripperBodyAboveTheTable() {
    Fixture f;
    f.workcell.table_top_z_m = 0.50;
    f.gripper.body_below_axis_m = 0.04;
    f.gripper.grip_below_top_m = 0.03;
    f.gripper.grasp_depth_m = 0.02;
    f.board.p_world_object_pick = Eigen::Vector3d(0.62, 0.50, 0.52);  // 3 cm under the top
    for (const char* name : {"to-object", "approach-object"}) {
      task::Phase& phase = f.phase(name);
      f.arm.T_world_tcp.translation() = Eigen::Vector3d(0.55, 0.50, 0.52);
      phase.onStart(f.ctx, f.inputs(0.0));
      for (int i = 0; i < 3; ++i) {
        task::PhaseCommand cmd;
        phase.onRunning(f.ctx, f.inputs(0.004 * i), cmd);
        QCOMPARE(int(cmd.motion), int(task::PhaseCommand::Motion::Pose));
        const double underside_z = cmd.T_world_goal.translation().z() - 0.04;
        QVERIFY2(
            underside_z > 0.50,
            qPrintable(
                QString("%1: the body's underside at %2 m").arg(name).arg(underside_z, 0, 'f', 3)));
      }
    }
  }

  /// A hand that comes to the object while the robot is down at it (to-object) stops it there;
  /// without a body tracker nothing is known and nothing waits.
  void aHandArrivingHoldsTheNextPhasesToo() {
    Fixture f;
    f.target.p_world_mean = kCube;
    f.personWithRightHandAt(kPalm);
    task::Phase& over = f.phase("over-object");
    over.onStart(f.ctx, f.inputs(0.0));
    task::PhaseCommand cmd;
    over.onRunning(f.ctx, f.inputs(0.0), cmd);
    QCOMPARE(int(cmd.motion), int(task::PhaseCommand::Motion::Pose));
    task::Phase& to = f.phase("to-object");
    to.onStart(f.ctx, f.inputs(0.0));
    cmd = {};
    to.onRunning(f.ctx, f.inputs(0.0), cmd);
    QCOMPARE(int(cmd.motion), int(task::PhaseCommand::Motion::Pose));
    f.personWithRightHandAt(kCube + Eigen::Vector3d(0.10, -0.10, 0.05));  // reaches for it
    cmd = {};
    to.onRunning(f.ctx, f.inputs(0.004), cmd);
    QCOMPARE(int(cmd.motion), int(task::PhaseCommand::Motion::Hold));
    task::Phase& approach = f.phase("approach-object");
    approach.onStart(f.ctx, f.inputs(0.0));
    cmd = {};
    approach.onRunning(f.ctx, f.inputs(0.004), cmd);
    QCOMPARE(int(cmd.motion), int(task::PhaseCommand::Motion::Hold));

    Fixture blind;
    blind.target.p_world_mean = kCube;
    task::Phase& over_blind = blind.phase("over-object");
    over_blind.onStart(blind.ctx, blind.inputs(0.0));
    cmd = {};
    over_blind.onRunning(blind.ctx, blind.inputs(0.0), cmd);
    QCOMPARE(int(cmd.motion), int(task::PhaseCommand::Motion::Pose));
  }
};

QTEST_GUILESS_MAIN(TestToHumanPhases)
#include "test_to_human_phases.moc"
