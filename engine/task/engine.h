#pragma once
// The engine: one control cycle at a time, on the clock it is handed. It reads the robot
// through RobotLink, runs perception on each new frame, keeps the target's estimate (with the
// tracking fallback of 004 §VI-A), runs the current task phase, and passes every command
// through the safety supervisor and guard. No widgets, no simulator, no wall clock.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/control/admittance.h"
#include "engine/control/arm_model.h"
#include "engine/control/servo.h"
#include "engine/control/wrist_force.h"
#include "engine/perception/perception.h"
#include "engine/robot/robot_link.h"
#include "engine/safety/guarded_robot.h"
#include "engine/safety/safety_supervisor.h"
#include "engine/task/engine_events.h"
#include "engine/task/engine_settings.h"
#include "engine/task/phases.h"
#include "engine/vision/tracking/target_tracker.h"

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
  double grasp_raise_m = 0.0;    ///< Blackboard::grasp_raise_m.
};

struct EngineOutcome {
  bool finished = false;
  bool success = false;
  std::string failure;  ///< DESIGN.md outcome name; empty on success.
  std::string detail;
  double started_s = 0.0;
  double duration_s = 0.0;
  std::vector<std::pair<std::string, double>> phase_durations_s;
  std::optional<double> grasp_error_m;  ///< The engine's own estimate, tcp to target at close.
  /// How much higher than the perceived grasp point the engine grasped, after a blocked
  /// approach (Blackboard::grasp_raise_m): 0 when it took the point as perceived.
  double grasp_raise_m = 0.0;
  double max_wrist_force_n = 0.0;  ///< Largest tared tool force.
  std::optional<double> min_body_distance_m;
  int safety_stops = 0;
  std::vector<std::string> announcements;  ///< English source strings, in order.
};

class Engine {
 public:
  Engine(RobotLink& link, perception::Perception& perception, control::ArmModel model,
         EngineSettings settings = {});

  /// Starts an episode at the robot's current pose (its home).
  void start(const TaskSpec& task, double now_s);
  /// The operator's cancel: the episode ends as "cancelled" after a safe end.
  void cancel();
  /// The operator's emergency stop: a protective stop at once, no safe end (nothing moves
  /// after it, not even a retreat); the episode ends as "emergency_stop".
  void emergencyStop(double now_s);
  /// One control cycle; call every settings().control_period_s on the handed clock.
  void update(double now_s);

  bool finished() const { return outcome_.finished; }
  const EngineOutcome& outcome() const { return outcome_; }
  const EngineTelemetry& telemetry() const { return telemetry_; }
  /// While a failed episode is still ending safely: its failure and detail.
  std::optional<std::pair<std::string, std::string>> pendingFailure() const;
  /// Events since the last call, oldest first.
  EventQueue drainEvents();
  const char* phaseName() const;
  const EngineSettings& settings() const { return settings_; }
  const control::ArmModel& model() const { return model_; }
  /// The last camera frame the engine read (its camera pose by the engine's model), and the
  /// percept perception made of it: the console's camera panes.
  const CameraFrame& lastFrame() const { return frame_; }
  const perception::Percept* lastPercept() const {
    return have_percept_ ? &last_percept_ : nullptr;
  }
  const perception::Request& perceptionRequest() const { return request_; }
  const TargetView& target() const { return target_; }
  const RobotState& robotState() const { return state_; }
  const control::ArmData& arm() const { return arm_; }
  const safety::SafetyVerdict& verdict() const { return supervisor_.verdict(); }
  const safety::SafetySettings& safetySettings() const { return supervisor_.settings(); }

 private:
  /// What every phase reads this cycle (the per-cycle fields are filled by update()).
  PhaseInputs inputsAt(double now_s) const;
  void enterPhase(std::size_t index, double now_s, const PhaseInputs& in);
  /// Ends the current phase (onHalted) and records how long it ran.
  void haltPhase(double now_s);
  void endEpisode(double now_s, std::string failure, std::string detail);
  void startSafeEnd(double now_s, std::string failure, std::string detail);
  void readFrames(double now_s);
  void applyPercepts(double now_s);
  void refreshTarget();
  Vector6d qAt(double stamp_s) const;
  void post(EngineEvent::Kind kind, double now_s, std::string text,
            EngineEvent::Priority priority = EngineEvent::Priority::Normal);
  void announce(double now_s, const char* text,
                EngineEvent::Priority priority = EngineEvent::Priority::Normal);
  void command(const PhaseCommand& cmd, const PhaseInputs& in, double now_s);
  Eigen::Vector3d towardHuman() const;
  void smoothSkeletonHand(double dt);

  RobotLink& link_;
  perception::Perception& perception_;
  control::ArmModel model_;
  EngineSettings settings_;
  safety::SafetySupervisor supervisor_;
  safety::GuardedRobot guard_;
  control::WristForceEstimator force_;
  control::ServoWorkspace servo_ws_;
  /// 004 §VI-B's zero-force loop: the yield it commands and its priority over the phase's.
  control::Admittance yield_;
  control::ZeroForcePriority zero_force_;
  vision::TargetTracker tracker_;

  TaskSpec task_;
  Blackboard board_;
  PhaseList phases_;
  std::size_t phase_index_ = 0;
  bool in_safe_end_ = false;
  bool cancel_requested_ = false;
  int retries_ = 0;
  double phase_started_s_ = 0.0;
  double last_update_s_ = 0.0;
  std::string pending_failure_, pending_detail_;

  RobotState state_;
  bool have_state_ = false;
  control::ArmData arm_;
  control::ArmData frame_arm_;
  Vector6d qd_command_ = Vector6d::Zero();
  std::optional<Skeleton> skeleton_;
  std::optional<BodySide> skeleton_side_;  ///< The arm held out to the robot.

  // Joint positions of the last second, to place a frame's camera at its exposure time.
  static constexpr std::size_t kHistory = 512;
  std::array<std::pair<double, Vector6d>, kHistory> q_history_{};
  std::size_t q_history_count_ = 0, q_history_next_ = 0;

  CameraFrame frame_;
  perception::Request request_;
  struct Pending {
    double ready_s;
    perception::Percept percept;
  };
  std::vector<Pending> pending_;
  perception::Percept last_percept_;
  bool have_percept_ = false;
  double fingers_seen_s_ = -1e9;
  TargetView target_;
  static constexpr int kMeanOf = 10;
  std::array<Eigen::Vector3d, kMeanOf> sightings_{};
  int sighting_count_ = 0, sighting_next_ = 0;

  safety::SafetyInputs safety_in_;
  EngineTelemetry telemetry_;
  EngineOutcome outcome_;
  EventQueue events_;
};

}  // namespace handover::task
