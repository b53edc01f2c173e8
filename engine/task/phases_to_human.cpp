// To the human (000 Fig. 3): look at the table → approach the object → grasp it from the surface
// (000 §3B) → lift → find the load-free hand → track it → over the palm → onto the palm → wait
// until the human takes it (pull or tap) → release → back off → home.

#include <algorithm>
#include <cmath>
#include <memory>

#include "engine/control/admittance.h"
#include "engine/control/guarded_descent.h"
#include "engine/control/tap_detector.h"
#include "engine/robot/skeleton.h"
#include "engine/task/announcements.h"
#include "engine/task/phases.h"
#include "engine/task/phases_common.h"

namespace handover::task {
namespace {

/// Looks at the table from above its near edge, the tool pitched down (a tool pointing
/// straight down runs the RX90's wrist into J5's limit).
Eigen::Isometry3d tableView(const PhaseContext& ctx, const PhaseInputs&) {
  const WorkcellGeometry& cell = ctx.workcell;
  const Eigen::Vector3d look_at(cell.table_view_look_at_xy_m.x(), cell.table_view_look_at_xy_m.y(),
                                cell.table_top_z_m);
  const Eigen::Vector3d p_tcp(cell.table_view_tcp_xy_m.x(), cell.table_view_tcp_xy_m.y(),
                              cell.table_top_z_m + cell.table_view_above_table_m);
  const Eigen::Vector3d d = look_at - p_tcp;
  const double yaw = std::atan2(d.y(), d.x());
  const double pitch = std::atan2(-d.z(), d.head<2>().norm());
  return makePose(turnedTool(ctx.board.T_world_home.linear(), yaw, pitch), p_tcp);
}

double pickYaw(const Eigen::Vector3d& p) {
  return std::atan2(p.y(), p.x());
}

/// The grip on the table object: from the robot's side, tool level and turned toward it.
Eigen::Isometry3d pickPose(const PhaseContext& ctx, double standoff_m, double lift_m) {
  const Eigen::Vector3d p_grasp = ctx.board.p_world_object_pick;
  const Eigen::Matrix3d R = turnedTool(ctx.board.T_world_home.linear(), pickYaw(p_grasp));
  Eigen::Vector3d p = p_grasp + R.col(2) * (ctx.gripper.grasp_depth_m - standoff_m);
  // Never lower than the gripper body allows: its underside (body_below_axis_m under the tool
  // axis, the pads ahead of it) stays kTableClearanceM above the table. On an object lower than
  // grip_below_top_m + body_below_axis_m (the 5 cm red cube: tcp 2 cm over the table) the pick
  // put the body 2 cm into the table top: 480 N on the wrist, the sensor saturated, every
  // to-human red-cube pick of population 2026 ended safety_force (12 of 14, truth). The pads
  // then hold the object's top band only (1.75 cm of the cube's 5 cm).
  constexpr double kTableClearanceM = 0.005;
  p.z() = std::max(p.z(),
                   ctx.workcell.table_top_z_m + ctx.gripper.body_below_axis_m + kTableClearanceM);
  p.z() += lift_m;
  return makePose(R, p);
}

// The touch goes down with the gripper body's underside (GripperModel::body_below_axis_m), the
// lowest part ahead of the wrist sensor: touching with the closed pads instead, which lie on the
// axis, read the top 6.3 mm low even with the exact arm model.

/// Above the table object, the tool level and turned toward it, the body's underside
/// EngineSettings::touch_object_clearance_m above its top.
Eigen::Isometry3d overObjectTop(const PhaseContext& ctx) {
  const Eigen::Vector3d p_grasp = ctx.board.p_world_object_pick;
  const Eigen::Matrix3d R = turnedTool(ctx.board.T_world_home.linear(), pickYaw(p_grasp));
  Eigen::Vector3d p = p_grasp + R.col(2) * ctx.settings.touch_object_past_near_face_m;
  p.z() += ctx.gripper.grip_below_top_m + ctx.gripper.body_below_axis_m +
           ctx.settings.touch_object_clearance_m;
  return makePose(R, p);
}

/// A pose goal near the table object, perception still on it (its track carries on into the
/// pick; nothing near it is the body).
void poseNearTableObject(const PhaseContext& ctx, const Eigen::Isometry3d& T_world_goal,
                         double max_speed_m_s, PhaseCommand& out) {
  out.perception.goal = perception::Goal::SurfaceObject;
  out.perception.object_id = ctx.task.object.id;
  out.motion = PhaseCommand::Motion::Pose;
  out.T_world_goal = T_world_goal;
  out.max_speed_m_s = max_speed_m_s;
}

/// Whether a hand of the person is at the table object (TablePickSettings::hand_clearance_m):
/// pointing at it, reaching for it, touching it. The pick holds still meanwhile; it goes on once
/// no hand was that near for hand_clear_s. Both arms of the body tracker count (the one that
/// points need not be the one held out later); without a tracker nothing is known, and nothing
/// waits. One watch for the whole pick (over-object to approach-object): a hand that came
/// during one phase must have left before the next moves.
class HandAtObjectWatch {
 public:
  /// True while the pick must wait (updates the watch; call once a cycle).
  bool blocks(const PhaseContext& ctx, const PhaseInputs& in) {
    const TablePickSettings& s = ctx.settings.table_pick;
    if (handNear(ctx, in, s.hand_clearance_m)) {
      blocked_ = true;
      clear_s_ = 0.0;
    } else if (blocked_) {
      clear_s_ += in.dt_s;
      blocked_ = clear_s_ < s.hand_clear_s;
    }
    return blocked_;
  }

 private:
  /// Near the object or over it: within `within_m` of the vertical segment from the pick point
  /// up to where the lift takes it (WorkcellGeometry::lift_from_table_m), the space the gripper
  /// goes through there — a hand held over the object is in the lift's way.
  static bool handNear(const PhaseContext& ctx, const PhaseInputs& in, double within_m) {
    if (!in.skeleton || !*in.skeleton || !(*in.skeleton)->tracked)
      return false;
    const Skeleton& body = **in.skeleton;
    const Eigen::Vector3d& p_pick = ctx.board.p_world_object_pick;
    for (const SkeletonArm* arm : {&body.left, &body.right}) {
      if (!(arm->hand_confidence > 0.0))
        continue;
      const Eigen::Vector3d& p_hand = arm->p_world_hand;
      Eigen::Vector3d p_column = p_pick;
      p_column.z() =
          std::clamp(p_hand.z(), p_pick.z(), p_pick.z() + ctx.workcell.lift_from_table_m);
      if ((p_hand - p_column).norm() < within_m)
        return true;
    }
    return false;
  }
  bool blocked_ = false;
  double clear_s_ = 0.0;
};

/// The pick waiting for a hand to leave the object: still, perception on the object.
PhaseResult waitForHand(const PhaseContext& ctx, PhaseCommand& out) {
  out.perception.goal = perception::Goal::SurfaceObject;
  out.perception.object_id = ctx.task.object.id;
  out.motion = PhaseCommand::Motion::Hold;
  return PhaseResult::running();
}

/// Freezes where the object was seen and goes above it.
class OverObjectPhase : public Phase {
 public:
  explicit OverObjectPhase(std::shared_ptr<HandAtObjectWatch> hand) : hand_(std::move(hand)) {}
  const char* name() const override { return "over-object"; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.transport_s; }
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override {
    ctx.board.p_world_object_pick = in.target->p_world_mean;
    *hand_ = HandAtObjectWatch();
  }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    if (hand_->blocks(ctx, in))
      return waitForHand(ctx, out);
    if (!ctx.settings.touch_object_top)
      return PhaseResult::success();
    poseNearTableObject(ctx, overObjectTop(ctx), ctx.settings.transport_speed_m_s, out);
    // Near enough (TablePickSettings::over_object_m): the touch starts 3 cm above the top.
    return reached(in.arm->T_world_tcp, out.T_world_goal, ctx.settings.table_pick.over_object_m)
               ? PhaseResult::success()
               : PhaseResult::running();
  }

 private:
  std::shared_ptr<HandAtObjectWatch> hand_;
};

/// Down onto the object's top until it bears on the gripper body, then up again. The grip's
/// height comes from where the top was touched, not from the table view: between that view
/// (tool pitched down, 0.4 m above the table) and the pick the arm model's error changes by up
/// to 8 mm vertically (natural-receiver, wandering-receiver in truth), and every millimetre of
/// it lands across the pads. Touched next to the pick pose the change is what is left. A
/// guarded descent (EngineSettings::touch_object: slow for the last part, up again on the first
/// step over the threshold), then up by touch_object_rise_m.
class TouchObjectPhase : public Phase {
 public:
  explicit TouchObjectPhase(std::shared_ptr<HandAtObjectWatch> hand) : hand_(std::move(hand)) {}
  const char* name() const override { return "touch-object"; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.approach_s; }
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override {
    control::GuardedDescentGoal goal;
    goal.T_world_goal = in.arm->T_world_tcp;
    // As far below the top seen as above; slow from just above where the top could be (the
    // body's underside starts touch_object_clearance_m over the top seen).
    const double clearance_m = ctx.settings.touch_object_clearance_m;
    goal.T_world_goal.translation().z() -= 2.0 * clearance_m;
    goal.z_world_slow_from_m = in.arm->T_world_tcp.translation().z() - clearance_m;
    control::startGuardedDescent(ctx.settings.touch_object, goal, in.f_ext_world.head<3>(),
                                 descent_);
    rising_ = false;
  }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    if (!ctx.settings.touch_object_top)
      return PhaseResult::success();
    if (hand_->blocks(ctx, in))
      return waitForHand(ctx, out);
    out.expect_contact = true;
    if (rising_) {  // clear of the top before to-object moves back
      poseNearTableObject(ctx, T_world_up_, ctx.settings.touch_object_rise_speed_m_s, out);
      return reached(in.arm->T_world_tcp, T_world_up_, ctx.settings.touch_object_rise_tolerance_m)
                 ? PhaseResult::success()
                 : PhaseResult::running();
    }
    const control::DescentStatus status =
        control::stepGuardedDescent(ctx.settings.touch_object, descent_, in.arm->T_world_tcp,
                                    in.f_ext_world.head<3>(), in.dt_s);
    poseNearTableObject(ctx, descent_.goal.T_world_goal, descent_.max_speed_m_s, out);
    if (status == control::DescentStatus::Contact) {
      const double top_z = in.arm->T_world_tcp.translation().z() - ctx.gripper.body_below_axis_m;
      const double pick_z = top_z - ctx.gripper.grip_below_top_m;
      if (std::abs(pick_z - ctx.board.p_world_object_pick.z()) <= ctx.settings.touch_object_gate_m)
        ctx.board.p_world_object_pick.z() = pick_z;
    }
    if (status != control::DescentStatus::Moving) {
      // (Reached: nothing there as low as the top could be, the height seen is kept.)
      rising_ = true;
      T_world_up_ = in.arm->T_world_tcp;
      T_world_up_.translation().z() += ctx.settings.touch_object_rise_m;
    }
    return PhaseResult::running();
  }

 private:
  control::GuardedDescentState descent_;
  Eigen::Isometry3d T_world_up_ = Eigen::Isometry3d::Identity();
  bool rising_ = false;
  std::shared_ptr<HandAtObjectWatch> hand_;
};

/// In front of the object, level at the grip's height: back first at the height it is at (the
/// body's underside is only 3 cm over the top there), then down.
class ToObjectPhase : public Phase {
 public:
  explicit ToObjectPhase(std::shared_ptr<HandAtObjectWatch> hand) : hand_(std::move(hand)) {}
  const char* name() const override { return "to-object"; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.transport_s; }
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override {
    lift_m_ =
        ctx.settings.touch_object_top
            ? std::max(0.0, in.arm->T_world_tcp.translation().z() -
                                pickPose(ctx, ctx.settings.waypoints.in_front_of_object_m, 0.0)
                                    .translation()
                                    .z())
            : 0.0;  // straight from the table view
  }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    if (hand_->blocks(ctx, in))
      return waitForHand(ctx, out);
    // Back at height first, a waypoint only: near it the body is behind the near face, and
    // down may begin.
    const TablePickSettings& pick = ctx.settings.table_pick;
    const double in_front_m = ctx.settings.waypoints.in_front_of_object_m;
    Eigen::Isometry3d goal = pickPose(ctx, in_front_m, lift_m_);
    if (lift_m_ > 0.0 && reached(in.arm->T_world_tcp, goal, pick.back_waypoint_m)) {
      lift_m_ = 0.0;
      goal = pickPose(ctx, in_front_m, 0.0);
    }
    poseNearTableObject(ctx, goal, ctx.settings.transport_speed_m_s, out);
    if (lift_m_ > 0.0)
      return PhaseResult::running();
    return reached(in.arm->T_world_tcp, out.T_world_goal, pick.in_front_m) ? PhaseResult::success()
                                                                           : PhaseResult::running();
  }

 private:
  double lift_m_ = 0.0;
  std::shared_ptr<HandAtObjectWatch> hand_;
};

/// 000 §3B: "it will move 20 mm in z direction toward the object before establishing any
/// contact"; then contact is searched for by force. Here the tool axis is the approach (z):
/// the tcp goes in until the pads are around the object, and a push on the face ends it early
/// (a guarded descent along the tool axis, EngineSettings::approach_object).
class SurfaceGraspApproachPhase : public Phase {
 public:
  explicit SurfaceGraspApproachPhase(std::shared_ptr<HandAtObjectWatch> hand)
      : hand_(std::move(hand)) {}
  const char* name() const override { return "approach-object"; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.approach_s; }
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override {
    control::GuardedDescentGoal goal;
    goal.T_world_goal = pickPose(ctx, 0.0, 0.0);
    control::startGuardedDescent(ctx.settings.approach_object, goal, in.f_ext_world.head<3>(),
                                 descent_);
  }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    if (hand_->blocks(ctx, in))
      return waitForHand(ctx, out);
    const control::DescentStatus status =
        control::stepGuardedDescent(ctx.settings.approach_object, descent_, in.arm->T_world_tcp,
                                    in.f_ext_world.head<3>(), in.dt_s);
    out.motion = PhaseCommand::Motion::Pose;
    out.T_world_goal = descent_.goal.T_world_goal;
    out.max_speed_m_s = descent_.max_speed_m_s;
    out.gain_1_s = ctx.settings.approach_gain_1_s;
    out.expect_contact = true;
    out.about_to_close = true;
    return status == control::DescentStatus::Moving ? PhaseResult::running()
                                                    : PhaseResult::success();
  }

 private:
  control::GuardedDescentState descent_;
  std::shared_ptr<HandAtObjectWatch> hand_;
};

/// Straight up from the table, clear of the other objects (the tallest stands 0.27 m).
Eigen::Isometry3d liftObject(const PhaseContext& ctx, const PhaseInputs&) {
  return pickPose(ctx, ctx.settings.waypoints.lift_off_table_back_m,
                  ctx.workcell.lift_from_table_m);
}

/// The palm goes under the object's centre, its surface 1 cm below the object's bottom.
Eigen::Vector3d overPalm(const PhaseContext& ctx, const PhaseInputs&) {
  const Eigen::Matrix3d& R = ctx.board.T_world_home.linear();
  const HeldObjectOffsets held = heldObjectOffsets(ctx.gripper, ctx.task.object.size_m);
  const WaypointSettings& w = ctx.settings.waypoints;
  return -R.col(2) * held.ahead_m +
         Eigen::Vector3d(0, 0,
                         held.below_m + w.palm_point_below_surface_m + w.over_palm_clearance_m);
}

// The held object hides a palm below the camera, so the palm is watched and tracked from beside
// it (WaypointSettings::beside_palm_m). The approach then rises to the over-palm height there,
// at the tracking distance, and goes in level (ApproachPhase), so the object never passes under
// or through the fingers.

/// The camera's x (image right) in the world, level, at the tool's home orientation.
Eigen::Vector3d imageRightInWorld(const PhaseContext& ctx) {
  const control::ArmModel& model = ctx.model;
  const Eigen::Matrix3d R_tool_camera =
      (model.T_flange_tcp.inverse() * model.T_flange_camera).linear();
  Eigen::Vector3d x = ctx.board.T_world_home.linear() * R_tool_camera.col(0);
  x.z() = 0.0;
  return x.normalized();
}

Eigen::Vector3d besidePalm(const PhaseContext& ctx, const PhaseInputs&) {
  return ctx.board.beside_side * ctx.settings.waypoints.beside_palm_m * imageRightInWorld(ctx);
}

/// Beside the palm, and above it when it is held lower than the tcp can track from.
Eigen::Vector3d trackBesidePalm(const PhaseContext& ctx, const PhaseInputs& in) {
  const Eigen::Vector3d beside = besidePalm(ctx, in);
  return beside + upToTrackingHeight(ctx, in.target->p_world + beside);
}

/// The watch pose as far aside as the palm is tracked from, and level with the hand held out.
Eigen::Isometry3d watchHandFromBeside(const PhaseContext& ctx, const PhaseInputs& in) {
  Eigen::Isometry3d T = watchPose(ctx, in);
  T.translation() += besidePalm(ctx, in);
  // Level with the hand the body tracker sees held out, before vision has it; the workcell's
  // height where it sees none.
  const auto& hand = in.target->p_world_skeleton_hand;
  T.translation().z() = hand ? std::max(hand->z(), ctx.workcell.lowest_track_tcp_z_m)
                             : ctx.workcell.receiver_watch_z_m;
  return T;
}

/// Finds the receiver's open hand, first choosing which side of it the camera watches from: the
/// side nearer the robot's mid-plane (its base's y = 0). With the tool at its home orientation a
/// tcp far to the side runs the wrist into its limits: a palm held out 0.10 m to the robot's
/// right, watched 0.17 m further right, left the arm stuck short of it (population draws).
/// Chosen once per look, from the body tracker's hand, so the side does not flip while a
/// wandering hand crosses the middle.
class FindHandPhase : public FindTargetPhase {
 public:
  using FindTargetPhase::FindTargetPhase;
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override {
    if (const auto& hand = in.target->p_world_skeleton_hand) {
      const double aside_y = ctx.settings.waypoints.beside_palm_m * imageRightInWorld(ctx).y();
      ctx.board.beside_side =
          std::abs(hand->y() + aside_y) <= std::abs(hand->y() - aside_y) ? 1.0 : -1.0;
    }
    FindTargetPhase::onStart(ctx, in);
  }
};

/// From the table to the human high and from behind: the held object must not sweep through
/// the space where the human's hand is waiting.
Eigen::Isometry3d highWaypoint(const PhaseContext& ctx, const PhaseInputs&) {
  return makePose(ctx.board.T_world_home.linear(), ctx.workcell.handover_waypoint_m);
}

/// The wrist's reading with the object held in the air, where nothing can touch it: over-palm
/// takes it at its start, at the tracking distance from the hand (0.40 m); over-palm, onto-palm
/// and wait-take measure what the person does against it. The estimator does not subtract a
/// held object's weight (nor the sensor's drift since the tare), so the raw reading is the
/// object's weight, ~4 N down for the cracker box, not zero. Taken at onto-palm's start instead,
/// it held whatever the object already pressed on (pop-1801-5: a cracker box on a low forearm,
/// 9 N up), and the compliance drove the object back into the person once it was free.
struct InAirReading {
  Eigen::Vector3d f_world = Eigen::Vector3d::Zero();
  /// Over-palm ended on the object meeting the person: onto-palm must not push on into them.
  bool met_person = false;
};

/// The object touches the person somewhere: the force over the reading in the air above the
/// zero-force loop's contact threshold (ZeroForcePrioritySettings: 003 §IV-C's 5 N, held 30 ms,
/// longer than the inertia of a move's start) — wherever it comes from, not only up from a palm
/// or along a pull.
class ObjectContact {
 public:
  void reset() { above_s_ = 0.0; }
  bool update(const PhaseContext& ctx, const PhaseInputs& in, const InAirReading& in_air) {
    const control::ZeroForcePrioritySettings& s = ctx.settings.zero_force;
    const double f_n = (in.f_ext_world.head<3>() - in_air.f_world).norm();
    above_s_ = f_n > s.contact_threshold_n ? above_s_ + in.dt_s : 0.0;
    // Twice the threshold is a contact at once: the hold is there for the 7–8 N a fast move's
    // start leaves on the wrist for ~10 ms, and this slow approach leaves less. Against the
    // person's torso or forearm (stiff: 5 → 25 N in 20–30 ms at the approach speed) the 30 ms
    // hold let SF_force's 25 N come first (pop-2026-22, -94, truth).
    return above_s_ > s.contact_hold_s || f_n > 2.0 * s.contact_threshold_n;
  }

 private:
  double above_s_ = 0.0;
};

/// Over the palm (ApproachPhase to the palm) until the object meets the person on the way: it
/// stops there, and onto-palm, which ends on the same contact, hands over to wait-take's
/// compliance. Without the guard the level approach pushed on until the wrist read SF_force's
/// 25 N: a cracker box over a low-held palm met the forearm rising behind it and pressed it
/// with 21 N (pop-1801-5, truth).
class OverPalmPhase : public ApproachPhase {
 public:
  OverPalmPhase(GoalOffset offset, PhaseRef track_phase, std::shared_ptr<InAirReading> in_air)
      : ApproachPhase("over-palm", perception::Goal::LoadFreeHand, offset, true, track_phase),
        in_air_(std::move(in_air)) {}
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override {
    in_air_->f_world = in.f_ext_world.head<3>();
    in_air_->met_person = false;
    contact_.reset();
    ApproachPhase::onStart(ctx, in);
  }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    PhaseResult result = ApproachPhase::onRunning(ctx, in, out);
    if (result.status == PhaseResult::Status::Running && contact_.update(ctx, in, *in_air_)) {
      out.motion = PhaseCommand::Motion::Hold;
      in_air_->met_person = true;
      return PhaseResult::success();
    }
    return result;
  }

 private:
  std::shared_ptr<InAirReading> in_air_;
  ObjectContact contact_;
};

/// Lowers the object onto the palm until the palm bears it (the object's weight leaves the
/// gripper) or the human already pulls on it: a guarded descent by at most onto_palm_depth_m
/// (EngineSettings::onto_palm), the pull measured along the home tool axis, both against the
/// reading in the air; or until the object meets the person anywhere else (ObjectContact). When
/// over-palm already ended on such a contact it ends at once: it used to start its own 30 ms
/// watch and went on down meanwhile, into what the object already pressed on (pop-2026-146: a
/// book against the person's hand, 24 → 28 N on the wrist before wait-take yielded).
class OntoPalmPhase : public Phase {
 public:
  explicit OntoPalmPhase(std::shared_ptr<const InAirReading> in_air) : in_air_(std::move(in_air)) {}
  const char* name() const override { return "onto-palm"; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.approach_s; }
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override {
    control::GuardedDescentGoal goal;
    goal.T_world_goal = in.arm->T_world_tcp;
    goal.T_world_goal.translation().z() -= ctx.settings.onto_palm_depth_m;
    goal.axis_world_given = ctx.board.T_world_home.linear().col(2);  // away from the robot
    control::startGuardedDescent(ctx.settings.onto_palm, goal, in_air_->f_world, descent_);
    contact_.reset();
  }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    const control::DescentStatus status = control::stepGuardedDescent(
        ctx.settings.onto_palm, descent_, in.arm->T_world_tcp, in.f_ext_world.head<3>(), in.dt_s);
    out.motion = PhaseCommand::Motion::Pose;
    out.T_world_goal = descent_.goal.T_world_goal;
    out.max_speed_m_s = descent_.max_speed_m_s;
    out.near_human = true;
    out.expect_contact = true;
    if (in_air_->met_person || contact_.update(ctx, in, *in_air_)) {
      out.motion = PhaseCommand::Motion::Hold;
      return PhaseResult::success();
    }
    return status == control::DescentStatus::Moving ? PhaseResult::running()
                                                    : PhaseResult::success();
  }

 private:
  control::GuardedDescentState descent_;
  std::shared_ptr<const InAirReading> in_air_;
  ObjectContact contact_;
};

/// 000 §3E: both hold the object; the robot complies and lets go once the human pulls with
/// the desired force, or taps (002). The compliance yields to what the person does to the
/// object — the force over the reading in the air (InAirReading) — not to the object's own
/// weight: yielding to the raw reading drove the robot down (and toward the person, the
/// sensor's drift) at (|f| − dead band) / D for as long as the palm gave way, pressing the object
/// onto an open palm that never closes and the wrist behind it (never-grasps: 43.7 N on the
/// forearm in vision at seed 301, 19.0 N in truth; the wrist read 16 N).
class WaitTakePhase : public Phase {
 public:
  explicit WaitTakePhase(std::shared_ptr<const InAirReading> in_air) : in_air_(std::move(in_air)) {}
  const char* name() const override { return "wait-take"; }
  const char* announcement() const override { return announce::kHereItIsTakeIt; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.interact_s; }
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override {
    control::AdmittanceSettings a = ctx.settings.admittance;
    a.damping_ns_m *= ctx.settings.wait_take.damping_factor;  // the taking hand must feel it
    admittance_ = control::Admittance(a);
    control::PullReleaseSettings pull;
    pull.pull_force_n = ctx.settings.release_pull_n;
    pull.pull_direction_world = ctx.board.T_world_home.linear().col(2);
    pull_ = control::PullRelease(pull);
    tap_ = control::TapDetector(ctx.settings.tap);
    release_on_tap_ = ctx.settings.release_on_tap;
    p_world_start_ = in.arm->T_world_tcp.translation();
  }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    out.near_human = true;
    out.expect_contact = true;
    const Eigen::Vector3d f = in.f_ext_world.head<3>();
    out.motion = PhaseCommand::Motion::Twist;
    out.twist_world.head<3>() = admittance_.update(f - in_air_->f_world, in.dt_s);
    const bool pulled = pull_.update(in.now_s, f);
    // 002's tap, only if enabled: an open palm bearing the object also raises the upward force,
    // and letting go then drops the object of a receiver who never closes the hand.
    const bool tapped = tap_.update(in.now_s, f) && release_on_tap_;
    // A pull lets go at once: it is along the home tool axis, toward the person, where the palm
    // bearing the object does not push. Held back for the settle, a strong pull that began
    // while the object came over the palm reached SF_force's 25 N on the wrist first
    // (pop-2026-210: a 32 N pull, 21 N when the settle ended).
    if (pulled)
      return PhaseResult::success();
    // The palm taking the object's weight is itself a rise of the upward force: the tap (002)
    // counts only once the robot has rested on the palm for a moment.
    if (in.in_phase_s < ctx.settings.wait_take.settle_s) {
      tap_.reset();
      return PhaseResult::running();
    }
    // Drawn toward the person while they still pull: taken, however weak the pull.
    const Eigen::Vector3d toward_person = ctx.board.T_world_home.linear().col(2);
    const WaitTakeSettings& s = ctx.settings.wait_take;
    const bool drawn = (in.arm->T_world_tcp.translation() - p_world_start_).dot(toward_person) >=
                           s.drawn_release_m &&
                       (f - in_air_->f_world).dot(toward_person) >= s.drawn_min_pull_n;
    return tapped || drawn ? PhaseResult::success() : PhaseResult::running();
  }

 private:
  Eigen::Vector3d p_world_start_ = Eigen::Vector3d::Zero();
  control::Admittance admittance_;
  control::PullRelease pull_;
  control::TapDetector tap_;
  bool release_on_tap_ = false;
  std::shared_ptr<const InAirReading> in_air_;
};

Eigen::Isometry3d backOff(const PhaseContext& ctx, const PhaseInputs& in) {
  const WaypointSettings& w = ctx.settings.waypoints;
  return backAndUp(in.arm->T_world_tcp, w.back_away_m, w.back_away_up_m);
}

}  // namespace

PhaseList toHumanPhases() {
  PhaseList phases;
  // Home faces the person: raising from it is a move in front of the human.
  phases.add<MovePhase>("raise", nullptr, &raisedHome, &EngineSettings::transport_speed_m_s,
                        MovePhase::kNearHuman);
  phases.add<FindTargetPhase>("find-object", announce::kLookingForObject,
                              perception::Goal::SurfaceObject, &tableView);
  const auto hand_at_object = std::make_shared<HandAtObjectWatch>();
  phases.add<OverObjectPhase>(hand_at_object);
  phases.add<TouchObjectPhase>(hand_at_object);
  phases.add<ToObjectPhase>(hand_at_object);
  phases.add<SurfaceGraspApproachPhase>(hand_at_object);
  phases.add<ClosePhase>(false, perception::Goal::SurfaceObject, std::nullopt);
  phases.add<MovePhase>("lift", announce::kBringingIt, &liftObject,
                        &EngineSettings::leave_speed_m_s);
  // High and from behind: straight from the table to the watch pose folds the elbow into J3's
  // limit and sweeps the object past the waiting hand. The wrist first turns to its branch
  // with J4 near 0 (here, far from the person): the pick leaves it on the other (J4 ~185°),
  // from which a left hand or a hand held aside needs J4 ~255–267°, into its 270° limit.
  phases.add<MovePhase>("to-human", nullptr, &highWaypoint, &EngineSettings::transport_speed_m_s,
                        MovePhase::kWristToCentre);
  const PhaseRef find_hand =
      phases.add<FindHandPhase>("find-hand", announce::kHoldHandOut, perception::Goal::LoadFreeHand,
                                &watchHandFromBeside, &besidePalm);
  const PhaseRef track_hand =
      phases.add<TrackPhase>("track-hand", announce::kSeeHandKeepStill,
                             perception::Goal::LoadFreeHand, &trackBesidePalm, find_hand);
  const auto in_air = std::make_shared<InAirReading>();
  phases.add<OverPalmPhase>(&overPalm, track_hand, in_air);
  phases.add<OntoPalmPhase>(in_air);
  phases.add<WaitTakePhase>(in_air);
  phases.add<ReleasePhase>(nullptr, true);
  phases.add<MovePhase>("back-off", nullptr, &backOff, &EngineSettings::leave_speed_m_s,
                        MovePhase::kRetreat | MovePhase::kNearHuman);
  // In joints: the Cartesian line home from a wrist turned toward the hand crosses J5 = 0.
  // Home faces the person, as the raise from it: the move ends in front of the human, where a
  // person standing near is within the camera limit (population 2026: 11 draws tripped here).
  phases.add<HomePhase>(announce::kGoingHome, &EngineSettings::transport_speed_m_s,
                        MovePhase::kNearHuman);
  phases.check();
  return phases;
}

}  // namespace handover::task
