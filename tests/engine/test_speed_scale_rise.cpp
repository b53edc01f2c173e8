// The safety verdict's speed scale on its way to the robot (CommandPipeline): a drop slows the
// robot at once, a rise is ramped. The separation monitor's scale rises in one cycle from its
// minimum to 1 when the nearest body point enters the handover zone (the supervisor no longer
// counts it); passed on as it is, the tcp speed stepped fourfold within 4 ms under the approach,
// the wrist sensor read the tool's inertia as 5–7 N into the palm, and 003 §IV-C's 5 N close
// trigger closed the gripper 5–36 cm short of the object (population 2026, truth: most of the
// from-human "target lost while tracking" timeouts). A scripted robot (scripted_robot.h: it
// stands still and keeps what the engine commands) shows the commanded tcp speed cycle by cycle.

#include <QtTest>
#include <vector>

#include "engine/perception/perception.h"
#include "engine/task/engine.h"
#include "scripted_robot.h"

using namespace handover;

namespace {

/// Perception that finds no target and reports the nearest body point 0.46 m ahead of the
/// camera (just beyond the separation monitor's stop distance: its scale near the minimum)
/// while `body_near`, and no body point at all otherwise.
class SeesABody final : public perception::Perception {
 public:
  const perception::Percept& perceive(const perception::Request&,
                                      const CameraFrame& frame) override {
    out_ = {};
    out_.stamp_s = frame.stamp_s;
    out_.T_world_camera = frame.T_world_camera;
    if (body_near)
      out_.p_world_nearest_body =
          frame.T_world_camera.translation() + Eigen::Vector3d(0.46, 0.0, 0.0);
    return out_;
  }
  void reset() override {}
  bool body_near = true;

 private:
  perception::Percept out_;
};

struct Sample {
  double t_s;
  double speed_m_s;  ///< Commanded tcp speed, by the engine's model.
};

/// From-human's raise (a move near the human) on a robot that does not move, so the phase asks
/// for the same speed all along: the body near until `leave_s`, gone until `back_s`, near again.
std::vector<Sample> run(double leave_s, double back_s, double end_s) {
  test::ScriptedLink link;
  SeesABody perception;
  const task::EngineSettings settings;
  task::Engine engine(link, perception, control::loadArmModel(control::defaultArmModelPath()),
                      control::loadGripperModel(control::defaultGripperModelPath()),
                      task::loadWorkcell().geometry, settings);
  link.state_.q = sim::ArmParams{}.home_q;
  link.state_.gripper_width_m = settings.open_width_m;
  link.state_.wrench_sensor << 0.0, 0.0, -9.0, 0.0, 0.0, 0.0;
  task::TaskSpec spec;
  spec.kind = task::TaskKind::FromHuman;
  engine.start(spec, 0.0);
  std::vector<Sample> out;
  for (double t = 0.0; t < end_s; t += settings.control_period_s) {
    link.state_.stamp_s = t;
    perception.body_near = t < leave_s || t >= back_s;
    engine.update(t);
    double v = 0.0;
    if (link.last_motion.kind == MotionCommand::Kind::JointVelocity)
      v = (engine.arm().J_world_tcp * link.last_motion.qd).head<3>().norm();
    out.push_back({t, v});
  }
  return out;
}

double speedAt(const std::vector<Sample>& s, double t_s) {
  for (const Sample& x : s)
    if (x.t_s >= t_s)
      return x.speed_m_s;
  return s.back().speed_m_s;
}

}  // namespace

class TestSpeedScaleRise : public QObject {
  Q_OBJECT

 private slots:
  void aRisingScaleAcceleratesGently() {
    const double leave_s = 1.5, back_s = 3.0;
    const std::vector<Sample> s = run(leave_s, back_s, 3.5);
    const double dt = task::EngineSettings{}.control_period_s;
    const double slow = speedAt(s, leave_s - 0.1);
    const double fast = speedAt(s, back_s - 0.1);
    qInfo("commanded tcp speed: %.3f m/s with the body near, %.3f m/s after it left", slow, fast);
    QVERIFY2(slow > 0.0 && fast > 2.5 * slow, "the separation monitor slowed the move");
    // After the body point left: no step. The tool (1 kg on the wrist sensor, arm_model.json)
    // must not read as a push: at most 1 m/s² (1 N), a fifth of 003 §IV-C's 5 N close trigger.
    double max_accel = 0.0;
    for (std::size_t i = 1; i < s.size(); ++i)
      if (s[i].t_s > leave_s && s[i].t_s < back_s)
        max_accel = std::max(max_accel, (s[i].speed_m_s - s[i - 1].speed_m_s) / dt);
    qInfo("largest commanded tcp acceleration after the body left: %.2f m/s²", max_accel);
    QVERIFY2(max_accel < 1.0, "the speed scale's rise stepped the tcp speed");
  }

  void aFallingScaleSlowsAtOnce() {
    // ISO/TS 15066 §5.5.4: a person coming near slows the robot in the cycle the monitor sees
    // them (the body point arrives with a camera frame after back_s), not over a ramp.
    const double leave_s = 1.0, back_s = 2.5;
    const std::vector<Sample> s = run(leave_s, back_s, 3.0);
    const double fast = speedAt(s, back_s - 0.01);
    std::size_t i = 0;
    while (i < s.size() && (s[i].t_s < back_s || s[i].speed_m_s > 0.99 * fast))
      ++i;
    QVERIFY2(i < s.size(), "the body point coming back slowed the move");
    qInfo(
        "commanded tcp speed %.3f m/s before the body came back, %.3f m/s in the first cycle "
        "slower (%.3f s after)",
        fast, s[i].speed_m_s, s[i].t_s - back_s);
    QVERIFY(s[i].speed_m_s < 0.4 * fast);
  }
};

QTEST_GUILESS_MAIN(TestSpeedScaleRise)
#include "test_speed_scale_rise.moc"
