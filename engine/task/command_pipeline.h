#pragma once
// Every command a phase asks for, on its way to the robot: the pose or twist it wants becomes a
// tcp twist; 004 §VI-B's zero-force loop takes priority over it on an unexpected contact; the
// safety supervisor is told exactly what is about to be commanded and judges it (SF_body,
// SF_hand, SF_force, vision loss, link); the guard sends it, or stops, or lets only a retreat
// through; and the cycle's telemetry is written. No phase reaches the robot any other way.

#include <Eigen/Core>
#include <optional>

#include "engine/control/admittance.h"
#include "engine/control/arm_model.h"
#include "engine/control/servo.h"
#include "engine/robot/robot_link.h"
#include "engine/safety/guarded_robot.h"
#include "engine/safety/safety_inputs.h"
#include "engine/safety/safety_supervisor.h"
#include "engine/task/engine_settings.h"
#include "engine/task/episode_record.h"
#include "engine/task/phase.h"
#include "engine/task/target_estimator.h"

namespace handover::task {

/// One row of what the engine did this cycle: the recorder's CSV and the console's plots.
struct EngineTelemetry {
  double stamp_s = 0.0;
  const char* phase = "";
  Eigen::Vector2d visual_error_m = Eigen::Vector2d::Zero();  ///< 000 Eq. 6, camera x–y.
  int zone = -1;  ///< 000 Fig. 9's zone of |visual_error|; −1 without a target.
  vision::VisionStatus vision_status = vision::VisionStatus::Lost;
  bool target_seen = false;
  Eigen::Vector3d p_world_target = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_tcp = Eigen::Vector3d::Zero();  ///< By the engine's model.
  /// Where the phase sends the tcp (pose goals); the tcp itself otherwise.
  Eigen::Vector3d p_world_goal = Eigen::Vector3d::Zero();
  Wrench f_ext_world = Wrench::Zero();
  double gripper_width_m = 0.0;
  double gripper_force_n = 0.0;
  double speed_scale = 1.0;
  safety::Trip trip = safety::Trip::None;
  double body_distance_m = 0.0;  ///< 0 when no body point is seen.
  double grasp_raise_m = 0.0;    ///< Blackboard::grasp_raise_m, or grasp_lift_m when higher.
};

class CommandPipeline {
 public:
  CommandPipeline(RobotLink& link, const control::ArmModel& model, const EngineSettings& settings);

  /// A new episode: no trips, no joint velocity carried over.
  void reset();
  /// This cycle's answer of the link (`answered`: readState's result): the watchdog's input,
  /// and the guard's view of the robot.
  void observe(bool answered, const RobotState& state);
  /// What percepts tell the monitors (TargetEstimator::applyPercepts writes here).
  safety::SafetyInputs& safetyInputs() { return safety_in_; }
  /// A gripper command on its own (the episode's start opens the gripper).
  void gripper(const GripperCommand& command) { guard_.gripper(command, supervisor_.verdict()); }
  /// The phase's command this cycle, through the zero-force loop, the supervisor and the guard.
  const safety::SafetyVerdict& execute(const PhaseCommand& cmd, const PhaseInputs& in,
                                       const TargetEstimator& estimator, const Blackboard& board,
                                       const char* phase, EpisodeRecord& record);
  /// Stops the robot (the episode ended).
  void stop() { guard_.stop(); }

  const safety::SafetyVerdict& verdict() const { return supervisor_.verdict(); }
  const safety::SafetySettings& safetySettings() const { return supervisor_.settings(); }
  int totalTrips() const { return supervisor_.totalTrips(); }
  const EngineTelemetry& telemetry() const { return telemetry_; }

 private:
  Twist wantedTwist(const PhaseCommand& cmd, const control::ArmData& arm) const;
  /// Motion::Joints: the joint speeds straight toward cmd.q_goal (the tcp's speed capped).
  Vector6d jointMotion(const PhaseCommand& cmd, const PhaseInputs& in);
  void zeroForceLoop(const PhaseCommand& cmd, const PhaseInputs& in, const Blackboard& board,
                     const char* phase, EpisodeRecord& record, Twist& twist);
  void tellSafety(const PhaseCommand& cmd, const PhaseInputs& in, const TargetEstimator& estimator,
                  const Blackboard& board, const Twist& twist);
  /// qd_joints: a joint-space move's joint speeds (twist is what they make of the tcp).
  void send(const PhaseCommand& cmd, const PhaseInputs& in, const Twist& twist,
            const std::optional<Vector6d>& qd_joints, const safety::SafetyVerdict& verdict);
  void recordTelemetry(const PhaseCommand& cmd, const PhaseInputs& in,
                       const TargetEstimator& estimator, const Blackboard& board, const char* phase,
                       const safety::SafetyVerdict& verdict);

  const control::ArmModel& model_;
  const EngineSettings& settings_;
  safety::SafetySupervisor supervisor_;
  safety::GuardedRobot guard_;
  control::ServoWorkspace servo_ws_;
  /// 004 §VI-B's zero-force loop: the yield it commands and its priority over the phase's.
  control::Admittance yield_;
  control::ZeroForcePriority zero_force_;
  safety::SafetyInputs safety_in_;
  Vector6d qd_command_ = Vector6d::Zero();
  /// The speed scale passed on to the guard: the verdict's, its rises rate-limited.
  double applied_scale_ = 0.0;
  EngineTelemetry telemetry_;
};

}  // namespace handover::task
