#pragma once
// What the safety supervisor is told every control cycle. Plain values: the engine fills them
// from the newest RobotState, the newest usable Percept, the wrist-force estimate, the command
// it is about to send and the flags the current phase declares. updateFromState() and
// updateFromPercept() do the copying that needs no judgement.

#include <Eigen/Core>
#include <optional>

#include "engine/perception/perception.h"
#include "engine/robot/robot_link.h"

namespace handover::safety {

struct SafetyInputs {
  double now_s = 0.0;  ///< The engine's clock (the one the robot's stamps are on).

  // --- Link watchdog.
  /// RobotLink::readState returned true this cycle.
  bool link_answered = false;
  /// Stamp of the newest RobotState ever received; empty until the first one.
  std::optional<double> state_stamp_s;
  /// The wrist sensor is at its range (kFaultSensorSaturated): the force is not known.
  bool sensor_saturated = false;

  // --- Newest usable camera frame (SF_body, SF_hand, frame watchdog). Frames perception
  // marked `frame_invalid` are not usable and must not advance these.
  std::optional<double> percept_stamp_s;  ///< Exposure stamp; empty until the first one.
  Eigen::Vector3d p_world_camera = Eigen::Vector3d::Zero();  ///< Camera at that exposure.
  /// SF_body's cue (Percept::p_world_nearest_body): empty when no body point is in view.
  std::optional<Eigen::Vector3d> p_world_nearest_body;
  /// SF_hand's cue (Percept::fingers_in_grasp_area): empty when perception cannot tell.
  std::optional<bool> fingers_in_grasp_area;

  // --- The target (004 §VI-A vision loss; the handover zone's centre).
  /// The newest percept saw the target by vision itself (not a Degraded 004 estimate).
  bool target_seen = false;
  /// Exposure stamp of the newest frame that saw the target; empty if none has.
  std::optional<double> target_last_seen_s;
  /// Where the target is (world), seen or estimated: the centre of the handover zone.
  std::optional<Eigen::Vector3d> p_world_target;

  // --- Force and motion, world frame.
  /// The tared external force on the tool (control::WristForceEstimator), N.
  Eigen::Vector3d f_world_tool = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_tcp = Eigen::Vector3d::Zero();
  /// Linear tcp velocity the command being sent asks for (J·qd for joint commands), m/s.
  Eigen::Vector3d v_world_tcp_commanded = Eigen::Vector3d::Zero();
  /// Unit vector from the tcp toward the human (their hand). Zero when unknown: then the
  /// supervisor uses p_world_target − p_world_tcp, and if that is unknown too, treats every
  /// motion as toward the human and forbids retreats (away cannot be told).
  Eigen::Vector3d u_world_toward_human = Eigen::Vector3d::Zero();

  // --- What the current phase declares.
  /// The phase works in the handover zone (final approach, grasp, interaction): body points
  /// inside the zone do not count for SF_body, and the camera-distance limit gives way to the
  /// workspace limit alone (the torso is legitimately close to the camera at the grasp).
  bool near_human = false;
  /// The gripper may close this cycle or soon: SF_hand's fingers check trips.
  bool about_to_close = false;
  /// The phase pushes on purpose (contact search, placing, being driven by the human): the
  /// contact force limit applies, except toward the human (see SafetySettings).
  bool expect_contact = false;
  /// The phase servoes on the target: losing it slows down, then trips (004 §VI-A).
  bool needs_target = false;
};

/// Copies the link's answer of this cycle: `answered` is readState's result, `state` the
/// RobotState it filled (ignored when it did not answer). Also sets the tcp position.
void updateFromState(bool answered, const RobotState& state, SafetyInputs& inputs);

/// Copies a percept. An invalid frame (frame_invalid) changes nothing, so its staleness grows.
/// The target counts as seen when the status has a target and is not Degraded; the zone centre
/// follows the target whenever the packet has one (seen or a 004 estimate) and keeps its last
/// value when it is lost.
void updateFromPercept(const perception::Percept& percept, SafetyInputs& inputs);

}  // namespace handover::safety
