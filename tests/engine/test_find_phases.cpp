// Where the find phases look, for people who stand anywhere and hold a hand out high, low or
// aside (issue 18), driven with PhaseInputs a test writes (no robot, no simulator):
//  - find looks from where the body tracker sees the hand on the first look (it did only when
//    looking again: a hand aside or low was outside the watch pose's view, not_found);
//  - never from lower than the workcell's lowest tracking height (lower, near the base, the
//    elbow reaches J3's limit and the arm stops short);
//  - from-human looks half the held object's height above the hand and stands back by half its
//    widest side (a tall box held low was above the view, a long one's front inside the
//    Kinect's minimum range);
//  - to-human watches the palm from its side nearer the robot's mid-plane (from the far side a
//    palm held to the robot's right ran the wrist into its limits);
//  - tracking gates perception's candidates about the body tracker's hand once its track lies
//    farther from it than a held object's grasp point can.

#include <QtTest>
#include <optional>
#include <string>

#include "engine/control/arm_model.h"
#include "engine/control/gripper_model.h"
#include "engine/control/wrist_force.h"
#include "engine/robot/camera_intrinsics.h"
#include "engine/task/phases.h"
#include "engine/task/workcell.h"

using namespace handover;

namespace {

/// The shipped arm, gripper and workcell; a tracked person whose held-out hand the test places.
struct Fixture {
  explicit Fixture(task::TaskKind kind) {
    Eigen::Matrix3d R;  // home: the tool axis along world +x, toward the person
    R.col(0) = Eigen::Vector3d(0, 0, -1);
    R.col(1) = Eigen::Vector3d(0, 1, 0);
    R.col(2) = Eigen::Vector3d(1, 0, 0);
    board.T_world_home.linear() = R;
    arm.T_world_tcp = board.T_world_home;
    arm.T_world_tcp.translation() = Eigen::Vector3d(0.25, 0.08, 1.10);
    task.kind = kind;
    task.object.id = 9;
    task.object.size_m = Eigen::Vector3d(0.07, 0.07, 0.09);
    phases = kind == task::TaskKind::ToHuman ? task::toHumanPhases() : task::fromHumanPhases();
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
    in.target = &target;
    in.skeleton = &skeleton;
    return in;
  }
  /// Perception sees the target at p_world now, at full speed.
  void seeTargetAt(const Eigen::Vector3d& p_world) {
    target.seen = target.tracked = true;
    target.speed_scale = 1.0;
    target.p_world = target.p_world_mean = p_world;
    target.stamp_s = 10.0;
  }
  /// Where the phase sends the tcp, after its first cycle with the hand at p_hand.
  Eigen::Vector3d viewFor(const char* name, const Eigen::Vector3d& p_hand) {
    target.p_world_skeleton_hand = p_hand;
    task::Phase& find = phase(name);
    find.onStart(ctx, inputs(0.0));
    task::PhaseCommand cmd;
    find.onRunning(ctx, inputs(0.004), cmd);
    if (cmd.motion != task::PhaseCommand::Motion::Pose)
      qFatal("%s commands no pose", name);
    return cmd.T_world_goal.translation();
  }

  task::EngineSettings settings;
  control::ArmModel model = control::loadArmModel(control::defaultArmModelPath());
  control::GripperModel gripper = control::loadGripperModel(control::defaultGripperModelPath());
  task::WorkcellGeometry workcell = task::loadWorkcell().geometry;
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

class TestFindPhases : public QObject {
  Q_OBJECT

 private slots:
  void fromHumanLooksAtTheHeldObjectWhereverTheHandIs_data() {
    QTest::addColumn<Eigen::Vector3d>("hand");
    QTest::newRow("the catalogue's") << Eigen::Vector3d(0.65, 0.15, 0.80);
    QTest::newRow("0.3 m to the robot's right") << Eigen::Vector3d(0.70, -0.30, 0.85);
    QTest::newRow("0.3 m to its left, high") << Eigen::Vector3d(0.70, 0.30, 1.10);
    QTest::newRow("low") << Eigen::Vector3d(0.75, 0.0, 0.55);
  }
  void fromHumanLooksAtTheHeldObjectWhereverTheHandIs() {
    QFETCH(Eigen::Vector3d, hand);
    Fixture f(task::TaskKind::FromHuman);
    const Eigen::Vector3d view = f.viewFor("find-object", hand);
    // Level with the hand across, half the object's height above it (or the lowest tracking
    // height), at the tracking distance from it (the watch pose's x at the nearest), back by
    // half the object's depth.
    QVERIFY2(std::abs(view.y() - hand.y()) < 1e-9, qPrintable(QString::number(view.y())));
    const double want_z =
        std::max(hand.z() + 0.5 * f.task.object.size_m.z(), f.workcell.lowest_track_tcp_z_m);
    QVERIFY2(std::abs(view.z() - want_z) < 1e-9, qPrintable(QString::number(view.z())));
    const double standoff = f.settings.tracking_standoff_m + f.gripper.grasp_depth_m;
    const double want_x = std::max(hand.x() - standoff, f.workcell.watch_tcp_m.x()) - 0.5 * 0.07;
    QVERIFY2(std::abs(view.x() - want_x) < 1e-9, qPrintable(QString::number(view.x())));
  }

  void toHumanWatchesThePalmFromTheSideNearerTheMiddle_data() {
    QTest::addColumn<Eigen::Vector3d>("hand");
    QTest::newRow("the catalogue's") << Eigen::Vector3d(0.65, 0.15, 0.80);
    QTest::newRow("to the robot's right") << Eigen::Vector3d(0.70, -0.10, 0.85);
    QTest::newRow("far to the right") << Eigen::Vector3d(0.70, -0.30, 0.85);
    QTest::newRow("far to the left") << Eigen::Vector3d(0.70, 0.30, 0.85);
  }
  void toHumanWatchesThePalmFromTheSideNearerTheMiddle() {
    QFETCH(Eigen::Vector3d, hand);
    Fixture f(task::TaskKind::ToHuman);
    f.board.holding = true;
    const Eigen::Vector3d view = f.viewFor("find-hand", hand);
    const double beside = f.settings.waypoints.beside_palm_m;
    // Beside the palm, by the settings' distance, on the side nearer y = 0.
    QVERIFY2(std::abs(std::abs(view.y() - hand.y()) - beside) < 0.01,
             qPrintable(QString("view y %1").arg(view.y())));
    const double other_side_y = 2.0 * hand.y() - view.y();
    QVERIFY2(std::abs(view.y()) <= std::abs(other_side_y) + 1e-9,
             qPrintable(QString("view y %1, the other side %2").arg(view.y()).arg(other_side_y)));
  }

  void aTargetSeenThenHiddenInTheFirstLookIsVisionLost_data() {
    QTest::addColumn<int>("frames_seen");
    QTest::addColumn<QString>("failure");
    QTest::newRow("one frame (a false match)") << 1 << "not_found";
    QTest::newRow("a sighting's frames") << task::EngineSettings{}.find.sightings << "vision_lost";
  }
  void aTargetSeenThenHiddenInTheFirstLookIsVisionLost() {
    // A giver who hides the hand the robot has just seen, on its first look (population 2026
    // hidden-long draws: "not_found" although it had seen the object for 1-2 s).
    QFETCH(int, frames_seen);
    QFETCH(QString, failure);
    Fixture f(task::TaskKind::FromHuman);
    task::Phase& find = f.phase("find-object");
    find.onStart(f.ctx, f.inputs(0.0));
    task::PhaseCommand cmd;
    // Seen on the way to the view pose (never at it: too few for a sighting), then gone.
    for (int i = 0; i < 200; ++i) {
      const double t = 0.004 * (i + 1);
      const bool seen = i % 8 == 0 && i / 8 < frames_seen;  // one camera frame per 8 cycles
      f.target.seen = seen;
      f.target.tracked = i / 8 < frames_seen;  // trusted between the frames that see it
      if (seen)
        f.target.stamp_s = 10.0 + t;
      f.target.p_world = f.target.p_world_mean = Eigen::Vector3d(0.65, 0.15, 0.80);
      cmd = {};
      QVERIFY(find.onRunning(f.ctx, f.inputs(t), cmd).status == task::PhaseResult::Status::Running);
    }
    QCOMPARE(QString(find.timeoutFailure()), failure);
  }

  /// A receiver's palm held low (0.55–0.60 m, the population's lowest) is in the image from the
  /// view find-hand takes: the tool pitched down at it. Level, from the lowest tracking height
  /// with the camera 8 cm above the tcp, it lay 25–30° below the optical axis, outside the
  /// Kinect's 24.6° half view, and find-hand timed out (population 2026: 6 of 6 such hands).
  /// A hand the level view sees keeps the tool level.
  void toHumanLooksDownAtAHandHeldLow_data() {
    QTest::addColumn<Eigen::Vector3d>("hand");
    QTest::addColumn<bool>("level");
    QTest::newRow("0.55 m, near") << Eigen::Vector3d(0.70, 0.10, 0.55) << false;
    QTest::newRow("0.56 m, far and aside") << Eigen::Vector3d(0.86, -0.30, 0.56) << false;
    QTest::newRow("0.60 m") << Eigen::Vector3d(0.80, 0.05, 0.60) << false;
    QTest::newRow("the catalogue's") << Eigen::Vector3d(0.65, 0.15, 0.80) << true;
    QTest::newRow("high") << Eigen::Vector3d(0.70, -0.10, 1.10) << true;
  }
  void toHumanLooksDownAtAHandHeldLow() {
    QFETCH(Eigen::Vector3d, hand);
    QFETCH(bool, level);
    Fixture f(task::TaskKind::ToHuman);
    f.board.holding = true;
    f.viewFor("find-hand", hand);
    task::PhaseCommand cmd;
    f.phase("find-hand").onRunning(f.ctx, f.inputs(0.008), cmd);
    const Eigen::Isometry3d T_world_camera =
        cmd.T_world_goal * f.model.T_flange_tcp.inverse() * f.model.T_flange_camera;
    const Eigen::Vector3d p_camera = T_world_camera.inverse() * hand;
    const CameraIntrinsics k = kinectIntrinsics();
    const Eigen::Vector2d px = k.project(p_camera);
    QVERIFY2(p_camera.z() > 0.4 && px.x() > 40 && px.x() < k.width - 40 && px.y() > 40 &&
                 px.y() < k.height - 40,
             qPrintable(QString("the hand at (%1, %2) px, %3 m ahead")
                            .arg(px.x())
                            .arg(px.y())
                            .arg(p_camera.z())));
    const double turned =
        Eigen::AngleAxisd(cmd.T_world_goal.linear() * f.board.T_world_home.linear().transpose())
            .angle();
    if (level)
      QVERIFY2(turned < 1e-9, qPrintable(QString::number(turned)));
    else
      QVERIFY2(turned > 0.0 && turned <= f.settings.look_down.max_pitch_rad + 1e-9,
               qPrintable(QString::number(turned)));
  }

  /// Tracking a receiver's palm held low turns the camera down at it as well; a hand the level
  /// camera sees well (held high) keeps the tool level, and a held object is tracked level
  /// (its approach goes in from the tracking pose: pitched, it ran into the object).
  void trackingTurnsTheCameraDownAtAHandHeldLow_data() {
    QTest::addColumn<bool>("to_human");
    QTest::addColumn<double>("hand_z");
    QTest::addColumn<bool>("turns_down");
    QTest::newRow("to-human, low") << true << 0.59 << true;
    QTest::newRow("from-human, low") << false << 0.59 << false;
    QTest::newRow("to-human, high") << true << 1.05 << false;
    QTest::newRow("from-human, high") << false << 1.05 << false;
  }
  void trackingTurnsTheCameraDownAtAHandHeldLow() {
    QFETCH(bool, to_human);
    QFETCH(double, hand_z);
    QFETCH(bool, turns_down);
    Fixture f(to_human ? task::TaskKind::ToHuman : task::TaskKind::FromHuman);
    f.board.holding = to_human;
    const Eigen::Vector3d hand(0.82, 0.0, hand_z);
    f.seeTargetAt(hand);
    f.arm.T_world_tcp.translation() =
        Eigen::Vector3d(0.40, 0.0, std::max(hand_z, f.workcell.lowest_track_tcp_z_m));
    task::Phase& track = f.phase(to_human ? "track-hand" : "track-object");
    track.onStart(f.ctx, f.inputs(0.0));
    task::PhaseCommand cmd;
    track.onRunning(f.ctx, f.inputs(0.004), cmd);
    QCOMPARE(int(cmd.motion), int(task::PhaseCommand::Motion::Twist));
    // Home's view is along world +x: turning it down is a rotation about world +y.
    const double w_down = cmd.twist_world.tail<3>().y();
    if (turns_down)
      QVERIFY2(w_down > 0.05, qPrintable(QString("%1 rad/s").arg(w_down)));
    else
      QVERIFY2(std::abs(w_down) < 1e-9, qPrintable(QString("%1 rad/s").arg(w_down)));
  }

  void trackingLooksAboutTheHandWhenTheTrackLeftIt_data() {
    QTest::addColumn<bool>("to_human");
    QTest::addColumn<double>("track_above_hand_m");
    QTest::addColumn<bool>("about_the_hand");
    // A held object's grasp point lies up to ~0.15 m above the palm; the head 0.4 m.
    QTest::newRow("from-human, on the object") << false << 0.12 << false;
    QTest::newRow("from-human, on the head") << false << 0.40 << true;
    QTest::newRow("to-human, on the palm") << true << 0.02 << false;
    QTest::newRow("to-human, on the face") << true << 0.45 << true;
  }
  void trackingLooksAboutTheHandWhenTheTrackLeftIt() {
    // A track that slid from the hand onto the torso or the head (population 2026 #0, vision)
    // confirmed itself: perception gated its candidates about the track. Away from the body
    // tracker's hand it gates them about the hand.
    QFETCH(bool, to_human);
    QFETCH(double, track_above_hand_m);
    QFETCH(bool, about_the_hand);
    Fixture f(to_human ? task::TaskKind::ToHuman : task::TaskKind::FromHuman);
    f.board.holding = to_human;
    const Eigen::Vector3d hand(0.80, -0.05, 0.95);
    const Eigen::Vector3d tracked = hand + Eigen::Vector3d(0.0, 0.0, track_above_hand_m);
    f.target.p_world_skeleton_hand = hand;
    f.seeTargetAt(tracked);
    f.arm.T_world_tcp.translation() = Eigen::Vector3d(0.40, -0.05, 1.00);
    task::Phase& track = f.phase(to_human ? "track-hand" : "track-object");
    track.onStart(f.ctx, f.inputs(0.0));
    task::PhaseCommand cmd;
    track.onRunning(f.ctx, f.inputs(0.004), cmd);
    QVERIFY(cmd.perception.p_world_expected.has_value());
    const Eigen::Vector3d& expected = *cmd.perception.p_world_expected;
    QVERIFY2(((about_the_hand ? hand : tracked) - expected).norm() < 1e-9,
             qPrintable(QString("expected at %1 m above the hand").arg(expected.z() - hand.z())));
  }

  void noViewBelowTheLowestTrackingHeight() {
    // A hand held at 0.55 m (a short person, or a low offer): looked at from 0.76 m, not from
    // its level, where the elbow cannot take the tool.
    Fixture f(task::TaskKind::ToHuman);
    f.board.holding = true;
    const Eigen::Vector3d view = f.viewFor("find-hand", Eigen::Vector3d(0.70, 0.10, 0.55));
    QCOMPARE(view.z(), f.workcell.lowest_track_tcp_z_m);
  }
};

QTEST_GUILESS_MAIN(TestFindPhases)
#include "test_find_phases.moc"
