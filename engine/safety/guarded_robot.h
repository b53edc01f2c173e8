#pragma once
// The guard no phase can bypass: it owns the engine's only RobotLink& for commands, and the
// phases are handed a GuardedRobot&, never the link. Every command passes the newest verdict
// of the one SafetySupervisor the guard was built with — a verdict copied, kept from an older
// cycle or made up is refused — so a phase cannot talk its way past a trip.
//
// On a trip: protectiveStop() every time motion is asked for, and nothing else moves the arm,
// except an explicit retreat() away from the human when the trip allows one. Otherwise motion
// is scaled by the verdict's speed_scale. A gripper command that would close (tighten) is
// refused while the verdict forbids closing (SF_hand, 000 §3D: never close on fingers).

#include <optional>
#include <string>

#include "engine/robot/robot_link.h"
#include "engine/safety/safety_supervisor.h"

namespace handover::safety {

struct GuardSettings {
  /// Fastest retreat, m/s: a retreat follows a trip, so slower than ISO 10218-1's 0.25 m/s
  /// reduced speed near a person (ours).
  double retreat_max_speed_m_s = 0.10;
  /// Fastest tool rotation during a retreat: a turning gripper sweeps toward whoever is near.
  double retreat_max_angular_rad_s = 0.3;
  /// A retreat's velocity must lie within this angle of straight away from the human (ours:
  /// 60°, so that "away" stays away with a few degrees of error in the direction).
  double retreat_cone_half_angle_rad = 1.0471975511965976;
  /// A gripper target this much below the reference width is a close (sensor noise of the
  /// measured width is well below it; half a millimetre cannot pinch).
  double close_tolerance_m = 0.0005;
};

class GuardedRobot {
 public:
  GuardedRobot(RobotLink& link, const SafetySupervisor& supervisor,
               const GuardSettings& settings = {});
  GuardedRobot(const GuardedRobot&) = delete;
  GuardedRobot& operator=(const GuardedRobot&) = delete;

  /// The engine feeds every fresh state: the measured gripper width tells a close from an open.
  void observe(const RobotState& state);

  /// Sends `wanted` scaled by the verdict's speed_scale, or on a trip (or a verdict not the
  /// supervisor's newest) a protective stop instead.
  void move(const MotionCommand& wanted, const SafetyVerdict& verdict);
  /// Like move() without a trip. With a trip that allows retreating (verdict.retreat_allowed),
  /// sends `away` if it is a tcp twist whose linear velocity points within the retreat cone
  /// away from the human, slowed to the retreat limits; anything else is refused and stops.
  void retreat(const MotionCommand& away, const SafetyVerdict& verdict);
  /// Like move() without a trip. With an SF_force trip that allows relief
  /// (verdict.relief_allowed), sends `along` if it is a tcp translation (no rotation) whose
  /// velocity lies within the retreat cone about the measured push (verdict.f_world), slowed
  /// to the retreat speed: the tool gives way to what presses on it, which can only lower that
  /// force. Anything else is refused and stops.
  void relieve(const MotionCommand& along, const SafetyVerdict& verdict);
  /// Sends the command unless it closes (target width below the reference width — the lower of
  /// the measured and the last commanded width — or more force at no wider a target) while the
  /// verdict forbids closing. Opening is allowed, except on a link trip (nothing is sent then).
  void gripper(const GripperCommand& wanted, const SafetyVerdict& verdict);
  /// Protective stop, always allowed.
  void stop();

  /// The last motion sent to the link (Hold after a protective stop).
  const MotionCommand& lastMotion() const { return last_motion_; }
  /// The last gripper command sent to the link, if any.
  const std::optional<GripperCommand>& lastGripper() const { return last_gripper_; }
  /// True when the last thing sent for the arm was a protective stop.
  bool stopped() const { return stopped_; }
  int refusedCount() const { return refused_; }   ///< Commands not forwarded.
  int stopCount() const { return stops_; }        ///< Protective stops sent.
  int retreatCount() const { return retreats_; }  ///< Retreat commands forwarded.
  int reliefCount() const { return reliefs_; }    ///< Relief commands forwarded.
  /// Why the most recent refusal happened ("" if none yet).
  const std::string& lastRefusal() const { return last_refusal_; }

 private:
  bool fromSupervisor(const SafetyVerdict& verdict) const {
    return &verdict == &supervisor_.verdict();
  }
  void refuse(const char* why);
  void protectiveStop();
  void send(const MotionCommand& command);

  RobotLink& link_;
  const SafetySupervisor& supervisor_;
  GuardSettings settings_;
  std::optional<double> measured_width_m_;
  MotionCommand last_motion_;
  std::optional<GripperCommand> last_gripper_;
  bool stopped_ = false;
  int refused_ = 0;
  int stops_ = 0;
  int retreats_ = 0;
  int reliefs_ = 0;
  std::string last_refusal_;
};

}  // namespace handover::safety
