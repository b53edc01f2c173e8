#pragma once
// The simulated RX90-like arm with wrist F/T sensor, two-finger gripper and eye-in-hand camera
// mount, as one Bullet Featherstone multibody with velocity-controlled joint motors.
//
// Wrench convention (wristWrench, trueWristWrench): the force and moment exerted BY the tool
// side (gripper body, camera, fingers and whatever they hold or touch) ON the sensor, expressed
// in the sensor frame (T_flange_sensor: flange axes, origin on the sensor's tool-side face),
// moment about that origin. At rest it reads the weight of the tool side: with the tool pointing
// down (sensor z = world -z) a held 0.2 kg adds (0, 0, +1.962) N; with the tool level at home
// (sensor x = world -z) it adds (+1.962, 0, 0) N. Gravity of the gripper itself is NOT removed
// (tare it like a real sensor). Force/torque first, N and N·m.
//
// Usage per physics step: arm.preStep(); world.step(); arm.postStep();
// The arm must be destroyed before its BulletWorld.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "engine/robot/spatial.h"
#include "sim/physics/arm_geometry.h"
#include "sim/physics/arm_kinematics.h"
#include "sim/physics/arm_params.h"
#include "sim/physics/ft_sensor_model.h"
#include "sim/render/draw_item.h"

class btCollisionObject;
class btCollisionShape;
class btMultiBody;
class btMultiBodyConstraint;
class btMultiBodyJointMotor;
class btMultiBodyLinkCollider;
struct btMultiBodyJointFeedback;

namespace handover::sim {

class BulletWorld;
class FingerGear;

class SimArm {
 public:
  SimArm(BulletWorld& world, const ArmParams& params, const Eigen::Isometry3d& T_world_base,
         std::uint64_t noise_seed);
  ~SimArm();
  SimArm(const SimArm&) = delete;
  SimArm& operator=(const SimArm&) = delete;

  /// Teleports the joints (clamped to limits), zero velocity; the command becomes "hold here".
  void resetJointPositions(const Vector6d& q);
  /// Teleports the fingers to a width (clamped to the travel); the gripper holds it.
  void resetGripperWidth(double width_m);

  /// Joint velocities, clamped to each joint's max speed and slowed to stop at the limits.
  /// Every command (also tcp twists and the protective stop) is reached with bounded joint
  /// accelerations (JointSpec::max_accel_rad_s2, all joints scaled together so the direction
  /// of motion is kept), as a real controller ramps: a velocity step in one 1 ms physics step
  /// would put ~100 N of inertial force per 0.1 m/s on the wrist sensor.
  void commandJointVelocities(const Vector6d& qd);
  /// Tcp twist [v; ω] in world, resolved every step with the true Jacobian (damped least
  /// squares), scaled down as a whole if a joint would exceed its speed. For scripted motion in
  /// the simulator's own tools; the engine uses its own model.
  void commandTcpTwist(const Twist& v_world_tcp);
  /// Drives the width toward target_width_m. If something stops the fingers first they squeeze
  /// it with at most max_force_n per finger (the clamping force on the object). To grasp,
  /// command a width below the object's.
  void commandGripper(double target_width_m, double max_force_n);
  /// Zero velocity and hold the current joint positions (position-corrected, so gravity does
  /// not make it creep).
  void protectiveStop();

  void preStep();   ///< Applies the command to the motors; call before BulletWorld::step().
  void postStep();  ///< Reads the sensors; call after BulletWorld::step().

  Vector6d q() const;
  Vector6d qd() const;
  Eigen::Isometry3d T_world_base() const { return T_world_base_; }
  Eigen::Isometry3d T_world_flange() const;  ///< From Bullet's link pose (the truth).
  Eigen::Isometry3d T_world_tcp() const { return T_world_flange() * T_flange_tcp(); }
  Eigen::Isometry3d T_world_sensor() const { return T_world_flange() * T_flange_sensor(); }
  Eigen::Isometry3d T_world_camera() const { return T_world_flange() * T_flange_camera(); }
  Eigen::Isometry3d T_flange_tcp() const { return kinematics_.T_flange_tcp(); }
  Eigen::Isometry3d T_flange_sensor() const { return kinematics_.T_flange_sensor(); }
  /// Optical frame: z along the tool axis, x right, y down; offset from the tool axis.
  Eigen::Isometry3d T_flange_camera() const { return kinematics_.T_flange_camera(); }

  Wrench wristWrench() const { return measured_wrench_; }  ///< With noise and saturation.
  Wrench trueWristWrench() const { return true_wrench_; }  ///< Noise-free, unsaturated.

  double gripperWidth() const;  ///< Distance between the pads, m.
  /// Clamping force per finger from the finger motors' effort (what a gripper reports from its
  /// motor current), N; ~0 while the fingers move freely.
  double gripperForce() const { return grip_force_n_; }

  /// True geometric Jacobian of the tcp in world: [v; ω] = J q̇.
  Matrix6d jacobian() const;
  const ArmKinematics& kinematics() const { return kinematics_; }
  const ArmParams& params() const { return params_; }

  void appendDrawItems(std::vector<DrawItem>& items) const;

  bool owns(const btCollisionObject* object) const;
  /// "arm", "gripper", "finger_left", "finger_right"; empty if not part of this arm.
  std::string_view partName(const btCollisionObject* object) const;
  /// Bullet's body, for tests and contact queries.
  const btMultiBody& multiBody() const { return *body_; }

 private:
  enum class Mode { JointVelocity, TcpTwist, Hold };

  void build();
  Eigen::Isometry3d T_world_joint(int link) const;  // link's joint frame (not its COM frame)
  void syncTransforms();
  Vector6d limitVelocities(const Vector6d& qd_wanted) const;
  Vector6d limitAcceleration(const Vector6d& qd_wanted) const;
  Wrench readSensor() const;

  BulletWorld& world_;
  ArmParams params_;
  ArmKinematics kinematics_;
  ArmGeometry geometry_;
  Eigen::Isometry3d T_world_base_;
  FtSensorModel ft_model_;

  Mode mode_ = Mode::Hold;
  Vector6d qd_command_ = Vector6d::Zero();
  Twist twist_command_ = Twist::Zero();
  Vector6d q_hold_ = Vector6d::Zero();
  Vector6d qd_reference_ = Vector6d::Zero();  // last velocity sent to the joint motors
  double gripper_target_width_m_ = 0.0;
  double gripper_max_force_n_ = 0.0;

  Wrench true_wrench_ = Wrench::Zero();
  Wrench measured_wrench_ = Wrench::Zero();
  double grip_force_n_ = 0.0;

  // Bullet objects. The multibody is destroyed last (constraints and colliders point to it).
  std::unique_ptr<btMultiBody> body_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::unique_ptr<btCollisionObject> pedestal_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;  // index = link
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints_;
  std::array<btMultiBodyJointMotor*, kNumArmJoints> joint_motors_{};
  std::array<btMultiBodyJointMotor*, 2> finger_motors_{};
  FingerGear* finger_gear_ = nullptr;
  std::unique_ptr<btMultiBodyJointFeedback> tool_feedback_;
};

}  // namespace handover::sim
