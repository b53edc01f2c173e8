#pragma once
// Phases both flows use: tracking a target with step zones at a safety distance, the blind
// approach, closing the gripper, moving to a pose, releasing.

#include "engine/control/close_trigger.h"
#include "engine/control/hand_stability.h"
#include "engine/control/line_of_sight.h"
#include "engine/task/phase.h"
#include "engine/task/phase_geometry.h"

namespace handover::task {

/// Where the tcp should be relative to the target when it is reached, as a function of the
/// target: p_tcp = p_target + offset (world).
using GoalOffset = Eigen::Vector3d (*)(const PhaseContext&, const PhaseInputs&);

using PoseFn = Eigen::Isometry3d (*)(const PhaseContext&, const PhaseInputs&);

/// Chooses the grasp's tool pitch when an approach starts (Blackboard::grasp_pitch_rad, _lift_m).
using GraspToolFn = void (*)(PhaseContext&, const PhaseInputs&);

/// Where the robot waits for a hand held out to it: the tcp well back from where people hold
/// their hands out (docs/scenarios.md: the palm ~0.65 m from the base, 0.80 m above it), so the
/// camera sees them from beyond the Kinect's 0.4 m minimum range.
Eigen::Isometry3d watchPose(const PhaseContext& ctx, const PhaseInputs& in);
/// Where the episode started (the robot's home).
Eigen::Isometry3d homePose(const PhaseContext& ctx, const PhaseInputs& in);
/// Home raised by 0.3 m: the RX90's elbow is near J3's limit at home, so every move starts up.
Eigen::Isometry3d raisedHome(const PhaseContext& ctx, const PhaseInputs& in);

/// Straight up from `p_world_tcp` to the lowest height the tcp tracks a hand from
/// (WorkcellGeometry::lowest_track_tcp_z_m); zero when it is that high already. Tracking adds
/// it to its goal, so the camera looks at a low hand from above its level.
Eigen::Vector3d upToTrackingHeight(const PhaseContext& ctx, const Eigen::Vector3d& p_world_tcp);

/// The tool's home orientation pitched down, about the level axis across the view, just enough
/// that the camera of a tcp at `p_world_tcp` sees `p_world_target` at most
/// LookDownSettings::within_rad below its optical axis (and by at most max_pitch_rad). A hand
/// held lower than the tcp can track from (upToTrackingHeight) is looked down at, not past;
/// any target a level camera sees well leaves the tool level.
Eigen::Matrix3d lookingDownAt(const PhaseContext& ctx, const Eigen::Vector3d& p_world_tcp,
                              const Eigen::Vector3d& p_world_target);

/// Waits, at a view pose, until perception reports the target (and its graspability).
class FindTargetPhase : public Phase {
 public:
  /// relook_offset: added to the view taken from where the body tracker says the hand is
  /// (nullptr: level with it).
  FindTargetPhase(const char* name, const char* announcement, perception::Goal goal, PoseFn view,
                  GoalOffset relook_offset = nullptr)
      : name_(name),
        announcement_(announcement),
        goal_(goal),
        view_(view),
        relook_offset_(relook_offset) {}
  const char* name() const override { return name_; }
  const char* announcement() const override { return announcement_; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.find_s; }
  const char* timeoutFailure() const override { return timeout_failure_; }
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override;
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override;

 private:
  const char* name_;
  const char* announcement_;
  perception::Goal goal_;
  PoseFn view_;
  GoalOffset relook_offset_;
  const char* timeout_failure_ = "not_found";
  Eigen::Isometry3d T_world_view_ = Eigen::Isometry3d::Identity();
  int sightings_ = 0;
  /// Fresh frames in a row that saw the target, from any pose (sightings_ counts at the view).
  int seen_in_row_ = 0;
  double last_seen_stamp_s_ = -1.0;
  int graspable_votes_ = 0;
  int not_graspable_votes_ = 0;
  double last_stamp_s_ = -1.0;
};

/// 000 §3C: step-zone tracking in the camera's x–y plane with a safety distance in z, until the
/// hand is stable and centred (zone 0). Then the target's grasp point is frozen.
class TrackPhase : public Phase {
 public:
  /// find_phase: where to look again when the target is lost.
  TrackPhase(const char* name, const char* announcement, perception::Goal goal, GoalOffset offset,
             PhaseRef find_phase)
      : name_(name),
        announcement_(announcement),
        goal_(goal),
        offset_(offset),
        find_phase_(find_phase) {}
  const char* name() const override { return name_; }
  const char* announcement() const override { return announcement_; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.track_s; }
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override;
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override;
  std::optional<PhaseRef> retryTarget() const override { return find_phase_; }

 private:
  const char* name_;
  const char* announcement_;
  perception::Goal goal_;
  GoalOffset offset_;
  PhaseRef find_phase_;
  /// Started with the tcp at the target (a retry from the close or the approach): backing off
  /// along the tool axis to the tracking distance first.
  bool backing_off_ = false;
  Eigen::Isometry3d T_world_back_ = Eigen::Isometry3d::Identity();
  control::HandStability stability_;
  double last_stamp_s_ = -1.0;
  int centred_cycles_ = 0;
  double lost_s_ = 0.0;
};

/// The approach in z toward a frozen target (the camera is too close to see it: a Kinect has
/// no depth below 0.4 m), slow, ending on the close triggers of 003 §IV-C.
class ApproachPhase : public Phase {
 public:
  /// track_phase: where to go back when the hand moved during the approach.
  /// grasp_tool: sets the grasp's tool pitch as the approach starts (nullptr: horizontal).
  ApproachPhase(const char* name, perception::Goal goal, GoalOffset offset, bool to_palm,
                PhaseRef track_phase, GraspToolFn grasp_tool = nullptr)
      : name_(name),
        goal_(goal),
        offset_(offset),
        to_palm_(to_palm),
        track_phase_(track_phase),
        grasp_tool_(grasp_tool) {}
  const char* name() const override { return name_; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.approach_s; }
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override;
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override;
  std::optional<PhaseRef> retryTarget() const override { return track_phase_; }

 private:
  /// Blocked short of the goal: back to the tracking distance, then track again.
  PhaseResult backOff(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out);
  /// The grasp point follows the newest sighting, or the colour image's lines of sight.
  void followGraspPoint(PhaseContext& ctx, const TargetView& target);
  /// In toward `goal` until the close triggers (003 §IV-C) or the arrive tolerance.
  PhaseResult closeIn(PhaseContext& ctx, const PhaseInputs& in, const Eigen::Isometry3d& goal,
                      PhaseCommand& out);
  void startBackOff(PhaseContext& ctx, const PhaseInputs& in, double distance_m);

  const char* name_;
  perception::Goal goal_;
  GoalOffset offset_;
  bool to_palm_;
  PhaseRef track_phase_;
  GraspToolFn grasp_tool_;
  control::CloseTrigger trigger_;
  std::optional<Eigen::Vector3d> p_world_skeleton_start_;
  /// How long neither the camera nor the body tracker has seen the hand.
  double lost_s_ = 0.0;
  /// Onto a palm tracked from below the over-palm height (to-human tracks it from beside, level
  /// with it): up first, at the tracking distance, so the held object never passes under the
  /// fingers.
  bool rising_ = false;
  Eigen::Vector3d p_world_rise_ = Eigen::Vector3d::Zero();
  /// Blocked short of the goal: backing off to the tracking distance (where the camera sees
  /// the target again) before tracking it once more for a raised grasp.
  bool backing_off_ = false;
  Eigen::Isometry3d T_world_back_ = Eigen::Isometry3d::Identity();
  /// Below the depth sensor's range: the grasp point from the colour image's lines of sight,
  /// anchored at the last 3D sighting; the newest line used.
  control::LineOfSightFilter line_of_sight_;
  double last_bearing_s_ = -1.0;
};

/// The fingers opened only clear of the object's widest side (ClosePhaseSettings::
/// wider_than_object_m), no wider than fully open: opened all the way next to a hand, the
/// palm-side finger sweeps into the palm.
GripperCommand openClearOfObject(const PhaseContext& ctx);

/// Whether the pads, pressing, stopped narrower than the (rigid) held object's narrowest side
/// by more than its tolerance (ClosePhaseSettings::narrower_than_object_m, or
/// narrower_than_round_object_m for a "cylinder") and not shut: what they squeeze is soft — the
/// giver's hand, not the object (000 §3E SF_hand: the robot never closes on the hand).
bool squeezingSomethingNarrower(const PhaseContext& ctx, const PhaseInputs& in);

/// Closes on the object and checks that something is held (003 §IV-C: a fist is a failure).
class ClosePhase : public Phase {
 public:
  /// retry_phase: where to go back when the fingers close on nothing (none: fail).
  ClosePhase(bool human_holds, perception::Goal goal, std::optional<PhaseRef> retry_phase)
      : human_holds_(human_holds), goal_(goal), retry_phase_(retry_phase) {}
  const char* name() const override { return "close"; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.grasp_s; }
  const char* timeoutFailure() const override { return "dropped"; }
  void onStart(PhaseContext&, const PhaseInputs&) override { blocked_s_ = 0.0; }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override;
  std::optional<PhaseRef> retryTarget() const override { return retry_phase_; }

 private:
  bool human_holds_;
  perception::Goal goal_;
  std::optional<PhaseRef> retry_phase_;
  double blocked_s_ = 0.0;  ///< How long the pads have been stopped wider than the object.

  /// The pads are on what holds the object, not on it: open, raise the grasp as after a blocked
  /// approach (onto the object's free top band) and go back (none left: `failure`).
  PhaseResult openRaisedAndRetry(PhaseContext& ctx, PhaseCommand& out, const char* failure,
                                 const char* why) const;
};

/// Moves the tcp to a pose computed on entry.
class MovePhase : public Phase {
 public:
  using GoalFn = PoseFn;
  enum Flags { kNone = 0, kRetreat = 1, kNearHuman = 2, kWristToCentre = 4 };
  /// speed: the EngineSettings field that caps the move (transport_speed_m_s, ...);
  /// kRetreat: moving away from the human (the guard lets it through after a trip);
  /// kNearHuman: the move starts in the handover zone (SF_body's camera limit does not apply);
  /// kWristToCentre: first, where J4 is more than 90° from the middle of its range, the wrist
  /// turns in joints to its other branch for the same tool pose (control::otherWristSolution),
  /// if the tool tilts no more than MoveSettings::wrist_turn_max_tilt_rad on the way;
  /// timeout: the PhaseTimeouts field that bounds it.
  MovePhase(const char* name, const char* announcement, GoalFn goal, double EngineSettings::*speed,
            int flags = kNone, double PhaseTimeouts::*timeout = &PhaseTimeouts::transport_s)
      : name_(name),
        announcement_(announcement),
        goal_fn_(goal),
        speed_(speed),
        timeout_(timeout),
        retreat_(flags & kRetreat),
        near_human_(flags & kNearHuman),
        wrist_to_centre_(flags & kWristToCentre) {}
  const char* name() const override { return name_; }
  const char* announcement() const override { return announcement_; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.*timeout_; }
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override;
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override;

 private:
  const char* name_;
  const char* announcement_;
  GoalFn goal_fn_;
  double EngineSettings::*speed_;
  double PhaseTimeouts::*timeout_;
  bool retreat_;
  bool near_human_;
  bool wrist_to_centre_;
  Eigen::Isometry3d goal_ = Eigen::Isometry3d::Identity();
  std::optional<Vector6d> q_wrist_turned_;  ///< While the wrist turns: the joints it turns to.
  Eigen::Isometry3d T_world_turn_ = Eigen::Isometry3d::Identity();  ///< The tcp pose meanwhile.
};

/// The other wrist branch for the tool pose at q if J4 is more than 90° from the middle of its
/// range (the handover's turn of ~±100° toward a hand then has room on either side) and the
/// straight joint path there tilts the tool by at most max_tilt_rad; empty otherwise.
std::optional<Vector6d> wristTurnToCentre(const control::ArmModel& model, const Vector6d& q,
                                          double max_tilt_rad);

/// Back to the joints the episode started at (Blackboard::q_home), straight in joint space at
/// a Cartesian move's tcp speed cap, done when the tcp is at home. A Cartesian line home can
/// cross the wrist singularity (J5 = 0) from the poses a handover leaves the wrist in — turned
/// toward a left hand or a hand held aside, J4 wound toward its limit — and the damped inverse
/// then crawls there for tens of seconds (population 2026: 22 to-human draws timed out at home
/// after the person had the object). Going home in joints also unwinds the wrist for the next
/// episode instead of leaving it flipped.
class HomePhase : public Phase {
 public:
  /// speed: the EngineSettings field that caps the tcp's speed; kRetreat / kNearHuman as for
  /// MovePhase.
  HomePhase(const char* announcement, double EngineSettings::*speed, int flags = MovePhase::kNone)
      : announcement_(announcement),
        speed_(speed),
        retreat_(flags & MovePhase::kRetreat),
        near_human_(flags & MovePhase::kNearHuman) {}
  const char* name() const override { return "home"; }
  const char* announcement() const override { return announcement_; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.home_s; }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override;

 private:
  const char* announcement_;
  double EngineSettings::*speed_;
  bool retreat_;
  bool near_human_;
};

/// Opens the gripper and waits for the fingers to clear.
class ReleasePhase : public Phase {
 public:
  /// near_human: letting go into a hand (to-human), not onto a surface.
  ReleasePhase(const char* announcement, bool near_human)
      : announcement_(announcement), near_human_(near_human) {}
  const char* name() const override { return "release"; }
  const char* announcement() const override { return announcement_; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.grasp_s; }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override;

 private:
  const char* announcement_;
  bool near_human_;
};

/// Opens the gripper; done once the fingers are clear of the object (then nothing is held).
PhaseResult openUntilClear(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out);

/// tcp speed by the engine's model: |J q̇| (linear part).
double tcpSpeed(const PhaseInputs& in);

}  // namespace handover::task
