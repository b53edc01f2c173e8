#pragma once
// The RobotLink seam (DESIGN.md): the only way the engine meets a robot, simulated or real.
// Everything crossing it is a value with a timestamp on the clock the engine was handed; no
// pointer into the robot's side survives a call, so a TCP implementation fits unchanged.

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>

#include "engine/robot/rgbd_frame.h"
#include "engine/robot/skeleton.h"
#include "engine/robot/spatial.h"

namespace handover {

/// Faults a robot controller reports; bit flags so a wire format can carry them as one word.
enum RobotFault : std::uint32_t {
  kFaultNone = 0,
  kFaultJointLimit = 1u << 0,       ///< A joint reached a limit and was stopped there.
  kFaultSensorSaturated = 1u << 1,  ///< The wrist sensor is at its range.
  kFaultProtectiveStop = 1u << 2,   ///< The controller holds in a protective stop.
};

/// One sample of the robot's state, as its controller reports it.
struct RobotState {
  double stamp_s = 0.0;            ///< When the controller sampled it.
  Vector6d q = Vector6d::Zero();   ///< Joint positions, rad.
  Vector6d qd = Vector6d::Zero();  ///< Joint velocities, rad/s.
  /// Tcp pose by the robot controller's own kinematics (its calibration, not the truth).
  Eigen::Isometry3d T_world_tcp = Eigen::Isometry3d::Identity();
  /// Force/torque by the tool side on the wrist sensor, in the sensor frame (flange axes),
  /// not tared: the gripper's weight is in it.
  Wrench wrench_sensor = Wrench::Zero();
  double gripper_width_m = 0.0;  ///< Distance between the pads.
  double gripper_force_n = 0.0;  ///< Clamping force per finger from the motor effort.
  std::uint32_t faults = kFaultNone;
};

/// Motion commands. Joint velocities are what a velocity-controlled arm (RX90) takes; a tcp
/// twist is resolved by the controller. Hold = stop and keep the current joints.
struct MotionCommand {
  enum class Kind { Hold, JointVelocity, TcpTwist };
  Kind kind = Kind::Hold;
  Vector6d qd = Vector6d::Zero();     ///< rad/s, for JointVelocity.
  Twist twist_world = Twist::Zero();  ///< [v; ω] of the tcp in world, for TcpTwist.
  static MotionCommand hold() { return {}; }
  static MotionCommand jointVelocity(const Vector6d& qd) {
    MotionCommand c;
    c.kind = Kind::JointVelocity;
    c.qd = qd;
    return c;
  }
};

struct GripperCommand {
  double width_m = 0.1;   ///< Target pad distance; below the object's width to grasp it.
  double force_n = 20.0;  ///< Most clamping force per finger.
};

/// A camera frame with the camera pose the robot's own kinematics gave at exposure.
using CameraFrame = RgbdFrame;

class RobotLink {
 public:
  virtual ~RobotLink() = default;

  /// The newest state; false when the link has none to give (dropped, not yet connected):
  /// `state` is then left as it was and the engine's watchdog judges how old it is.
  virtual bool readState(RobotState& state) = 0;
  /// The newest camera frame not yet read, if any. The buffers of `frame` are reused.
  virtual bool readFrame(CameraFrame& frame) = 0;
  /// A body tracker's newest skeleton, if the robot has a tracker and it sees a user.
  virtual std::optional<Skeleton> readSkeleton() = 0;

  virtual void sendMotion(const MotionCommand& command) = 0;
  virtual void sendGripper(const GripperCommand& command) = 0;
  /// Stops at once with bounded deceleration and holds; the next motion command resumes.
  virtual void protectiveStop() = 0;

  /// A short description for logs ("simulation natural-giver seed 1", "tcp 10.0.0.2:30002").
  virtual std::string describe() const = 0;
};

}  // namespace handover
