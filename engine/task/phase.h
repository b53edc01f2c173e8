#pragma once
// A task phase with an explicit lifecycle (BehaviorTree.CPP's StatefulActionNode): onStart when
// entered, onRunning every control cycle until it returns Success, Failure or Retry, onHalted
// when it is left for any reason (done, time-out, cancel, safety trip, link loss). A phase never
// sees the robot: it reads PhaseInputs and writes a PhaseCommand, which the engine passes through
// the safety guard — so no phase can bypass the monitors.

#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <string>

#include "engine/control/arm_model.h"
#include "engine/control/gripper_model.h"
#include "engine/control/wrist_force.h"
#include "engine/perception/perception.h"
#include "engine/robot/robot_link.h"
#include "engine/task/engine_settings.h"
#include "engine/task/task_spec.h"
#include "engine/task/workcell.h"

namespace handover::task {

/// The engine's belief about the target, refreshed at the camera rate.
struct TargetView {
  bool seen = false;     ///< Vision saw it in the newest percept.
  bool tracked = false;  ///< Seen, or degraded but still trusted (004 §VI-A).
  double degraded_for_s = 0.0;
  double speed_scale = 0.0;  ///< From the tracker: 1 seen, 0.3 degraded, 0 lost.
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();  ///< Where a centred grip goes.
  /// Mean of the last sightings (~0.3 s): a still hand's position without the per-frame noise
  /// of vision; what the blind approach aims at.
  Eigen::Vector3d p_world_mean = Eigen::Vector3d::Zero();
  double stamp_s = -1.0;  ///< Exposure time of the newest percept with the target.
  std::optional<bool> graspable;
  std::optional<double> object_width_m;
  bool fingers_in_grasp_area = false;  ///< Seen in any of the recent percepts (latched a while).
  /// The newest colour-only sighting (Percept::bearing_camera_grasp) as a line of sight in
  /// world, through the engine's camera pose at exposure; stamp < 0 before the first.
  struct Bearing {
    double stamp_s = -1.0;
    Eigen::Vector3d p_world_camera = Eigen::Vector3d::Zero();
    Eigen::Vector3d direction_world = Eigen::Vector3d::UnitZ();
  } bearing;
  /// The body tracker's hand nearest the target, low-pass filtered (τ 0.3 s: its joints jitter
  /// by centimetres per frame); empty without a tracked user.
  std::optional<Eigen::Vector3d> p_world_skeleton_hand;
};

/// What the robot holds and where things are, shared by the phases of one episode.
struct Blackboard {
  Eigen::Isometry3d T_world_home = Eigen::Isometry3d::Identity();
  /// The joints the episode started at (the robot's home): T_world_home by the engine's model.
  Vector6d q_home = Vector6d::Zero();
  Eigen::Vector3d p_world_grasp = Eigen::Vector3d::Zero();  ///< Frozen for the blind approach.
  Eigen::Vector3d p_world_object_pick = Eigen::Vector3d::Zero();
  double pick_yaw_rad = 0.0;
  bool holding = false;          ///< The gripper holds the object.
  bool human_holds_too = false;  ///< From-human between grip and release: never pull it away.
  std::optional<double> grasp_error_m;  ///< Engine's estimate, tcp to target when closing.
  /// How much higher than the perceived grasp point the pads go: raised after an approach that
  /// the human's hand blocked (EngineSettings::blocked_grasp_raise_m), 0 until then.
  double grasp_raise_m = 0.0;
  /// From the human: the tool pitched down by this for the grasp (0: horizontal, the home
  /// orientation), chosen when the approach starts and kept through lift, carry and put-down so
  /// the object stays upright; and the tcp this much above the perceived grasp point with it.
  double grasp_pitch_rad = 0.0;
  double grasp_lift_m = 0.0;
  std::optional<double> grasp_closed_s;
  /// The goal whose target has been seen: once seen, losing it for good is vision_lost, not
  /// not_found.
  perception::Goal seen_goal = perception::Goal::None;
  /// To-human: +1 watches the palm from beside it along the image's x, −1 from the other side
  /// (FindHandPhase chooses).
  double beside_side = 1.0;
};

struct PhaseInputs {
  double now_s = 0.0;
  double in_phase_s = 0.0;
  double dt_s = 0.0;
  const RobotState* state = nullptr;
  const control::ArmData* arm = nullptr;  ///< Engine model at state.q (FK + Jacobian).
  Wrench f_ext_world = Wrench::Zero();    ///< Tared, gravity-compensated, filtered.
  const TargetView* target = nullptr;
  const std::optional<Skeleton>* skeleton = nullptr;
};

/// What a phase asks for this cycle. Motion defaults to holding still.
struct PhaseCommand {
  /// Joints: straight in joint space to q_goal (T_world_goal is where that puts the tcp), the
  /// tcp's speed capped as for Pose.
  enum class Motion { Hold, Twist, Pose, Joints };
  Motion motion = Motion::Hold;
  Twist twist_world = Twist::Zero();
  Eigen::Isometry3d T_world_goal = Eigen::Isometry3d::Identity();
  Vector6d q_goal = Vector6d::Zero();
  double max_speed_m_s = 0.25;  ///< For Pose and Joints: the tcp's linear speed cap.
  /// A cap on the tcp's linear speed as it is sent, after the safety supervisor's speed scale
  /// (max_speed_m_s is scaled by it): where the phase wants no faster than this whatever the
  /// separation allows, without the two slowings multiplying.
  std::optional<double> max_sent_speed_m_s;
  /// For Pose and Joints: the proportional gain α of 004 Eq. 2 if not the servo's default (the
  /// final approach wants a stiffer one so it does not creep the last millimetres).
  std::optional<double> gain_1_s;
  std::optional<GripperCommand> gripper;
  perception::Request perception;
  // What the safety monitors must know about this motion (safety_settings.h).
  bool near_human = false;      ///< Working in the handover zone.
  bool about_to_close = false;  ///< SF_hand guards the close.
  bool expect_contact = false;  ///< Pushing on purpose (table, palm): not an obstacle.
  bool needs_vision = false;    ///< Vision loss matters (tracking).
  bool retreat = false;         ///< Moving away from the human (allowed after a trip).
};

/// A phase of the flow being built, by position: what a retry goes back to. Handed out by
/// PhaseList::add, so it names a phase that exists and comes before every phase added after it.
struct PhaseRef {
  std::size_t index = 0;
  friend bool operator==(PhaseRef, PhaseRef) = default;
};

struct PhaseResult {
  /// Retry: go back to the earlier phase `retry_to` (the hand moved away during the approach:
  /// track it again) — a careful robot tries again before it gives up.
  enum class Status { Running, Success, Failure, Retry };
  Status status = Status::Running;
  std::string failure;               ///< DESIGN.md outcome name on Failure.
  std::string detail;                ///< Human-readable why.
  std::optional<PhaseRef> retry_to;  ///< On Retry.
  static PhaseResult running() { return {}; }
  static PhaseResult success() { return {Status::Success, {}, {}, {}}; }
  static PhaseResult failed(std::string failure, std::string detail) {
    return {Status::Failure, std::move(failure), std::move(detail), {}};
  }
  static PhaseResult retry(PhaseRef phase, std::string detail) {
    return {Status::Retry, {}, std::move(detail), phase};
  }
};

struct PhaseContext {
  const EngineSettings& settings;
  const control::ArmModel& model;
  const control::GripperModel& gripper;
  const WorkcellGeometry& workcell;
  const TaskSpec& task;
  Blackboard& board;
  control::WristForceEstimator& force;
};

class Phase {
 public:
  virtual ~Phase() = default;
  virtual const char* name() const = 0;
  /// Spoken on entry (an English source string, context "Announcement"), or nullptr.
  virtual const char* announcement() const { return nullptr; }
  virtual double timeout_s(const PhaseTimeouts& t) const = 0;
  /// The outcome a time-out means here.
  virtual const char* timeoutFailure() const { return "timeout"; }
  virtual void onStart(PhaseContext&, const PhaseInputs&) {}
  virtual PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) = 0;
  /// Ends the phase, whatever ended it: success, failure, retry, time-out, cancel, a safety
  /// trip, the link lost, the emergency stop (PhaseRunner calls it on every exit).
  virtual void onHalted(PhaseContext&) {}
  /// The earlier phase this one may go back to, if any (checked when the flow is built).
  virtual std::optional<PhaseRef> retryTarget() const { return std::nullopt; }
};

}  // namespace handover::task
