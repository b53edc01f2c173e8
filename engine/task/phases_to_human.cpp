// To the human (000 Fig. 3): look at the table → approach the object → grasp it from the surface
// (000 §3B) → lift → find the load-free hand → track it → over the palm → onto the palm → wait
// until the human takes it (pull or tap) → release → back off → home.

#include <algorithm>
#include <cmath>

#include "engine/control/admittance.h"
#include "engine/control/guarded_descent.h"
#include "engine/control/tap_detector.h"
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

/// Freezes where the object was seen and goes above it.
class OverObjectPhase : public Phase {
 public:
  const char* name() const override { return "over-object"; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.transport_s; }
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override {
    ctx.board.p_world_object_pick = in.target->p_world_mean;
  }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    if (!ctx.settings.touch_object_top)
      return PhaseResult::success();
    poseNearTableObject(ctx, overObjectTop(ctx), ctx.settings.transport_speed_m_s, out);
    // Near enough (TablePickSettings::over_object_m): the touch starts 3 cm above the top.
    return reached(in.arm->T_world_tcp, out.T_world_goal, ctx.settings.table_pick.over_object_m)
               ? PhaseResult::success()
               : PhaseResult::running();
  }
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
};

/// In front of the object, level at the grip's height: back first at the height it is at (the
/// body's underside is only 3 cm over the top there), then down.
class ToObjectPhase : public Phase {
 public:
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
};

/// 000 §3B: "it will move 20 mm in z direction toward the object before establishing any
/// contact"; then contact is searched for by force. Here the tool axis is the approach (z):
/// the tcp goes in until the pads are around the object, and a push on the face ends it early
/// (a guarded descent along the tool axis, EngineSettings::approach_object).
class SurfaceGraspApproachPhase : public Phase {
 public:
  const char* name() const override { return "approach-object"; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.approach_s; }
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override {
    control::GuardedDescentGoal goal;
    goal.T_world_goal = pickPose(ctx, 0.0, 0.0);
    control::startGuardedDescent(ctx.settings.approach_object, goal, in.f_ext_world.head<3>(),
                                 descent_);
  }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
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

/// Lowers the object onto the palm until the palm bears it (the object's weight leaves the
/// gripper) or the human already pulls on it: a guarded descent by at most onto_palm_depth_m
/// (EngineSettings::onto_palm), the pull measured along the home tool axis.
class OntoPalmPhase : public Phase {
 public:
  const char* name() const override { return "onto-palm"; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.approach_s; }
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override {
    control::GuardedDescentGoal goal;
    goal.T_world_goal = in.arm->T_world_tcp;
    goal.T_world_goal.translation().z() -= ctx.settings.onto_palm_depth_m;
    goal.axis_world_given = ctx.board.T_world_home.linear().col(2);  // away from the robot
    control::startGuardedDescent(ctx.settings.onto_palm, goal, in.f_ext_world.head<3>(), descent_);
  }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    const control::DescentStatus status = control::stepGuardedDescent(
        ctx.settings.onto_palm, descent_, in.arm->T_world_tcp, in.f_ext_world.head<3>(), in.dt_s);
    out.motion = PhaseCommand::Motion::Pose;
    out.T_world_goal = descent_.goal.T_world_goal;
    out.max_speed_m_s = descent_.max_speed_m_s;
    out.near_human = true;
    out.expect_contact = true;
    return status == control::DescentStatus::Moving ? PhaseResult::running()
                                                    : PhaseResult::success();
  }

 private:
  control::GuardedDescentState descent_;
};

/// 000 §3E: both hold the object; the robot complies and lets go once the human pulls with
/// the desired force, or taps (002).
class WaitTakePhase : public Phase {
 public:
  const char* name() const override { return "wait-take"; }
  const char* announcement() const override { return announce::kHereItIsTakeIt; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.interact_s; }
  void onStart(PhaseContext& ctx, const PhaseInputs&) override {
    control::AdmittanceSettings a = ctx.settings.admittance;
    a.damping_ns_m *= ctx.settings.wait_take.damping_factor;  // the taking hand must feel it
    admittance_ = control::Admittance(a);
    control::PullReleaseSettings pull;
    pull.pull_force_n = ctx.settings.release_pull_n;
    pull.pull_direction_world = ctx.board.T_world_home.linear().col(2);
    pull_ = control::PullRelease(pull);
    tap_ = control::TapDetector(ctx.settings.tap);
    release_on_tap_ = ctx.settings.release_on_tap;
  }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    out.near_human = true;
    out.expect_contact = true;
    const Eigen::Vector3d f = in.f_ext_world.head<3>();
    out.motion = PhaseCommand::Motion::Twist;
    out.twist_world.head<3>() = admittance_.update(f, in.dt_s);
    const bool pulled = pull_.update(in.now_s, f);
    // 002's tap, only if enabled: an open palm bearing the object also raises the upward force,
    // and letting go then drops the object of a receiver who never closes the hand.
    const bool tapped = tap_.update(in.now_s, f) && release_on_tap_;
    // The palm taking the object's weight is itself a rise of the upward force: the tap (002)
    // counts only once the robot has rested on the palm for a moment.
    if (in.in_phase_s < ctx.settings.wait_take.settle_s) {
      tap_.reset();
      pull_.reset();
      return PhaseResult::running();
    }
    return pulled || tapped ? PhaseResult::success() : PhaseResult::running();
  }

 private:
  control::Admittance admittance_;
  control::PullRelease pull_;
  control::TapDetector tap_;
  bool release_on_tap_ = false;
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
  phases.add<OverObjectPhase>();
  phases.add<TouchObjectPhase>();
  phases.add<ToObjectPhase>();
  phases.add<SurfaceGraspApproachPhase>();
  phases.add<ClosePhase>(false, perception::Goal::SurfaceObject, std::nullopt);
  phases.add<MovePhase>("lift", announce::kBringingIt, &liftObject,
                        &EngineSettings::leave_speed_m_s);
  // High and from behind: straight from the table to the watch pose folds the elbow into J3's
  // limit and sweeps the object past the waiting hand.
  phases.add<MovePhase>("to-human", nullptr, &highWaypoint, &EngineSettings::transport_speed_m_s);
  const PhaseRef find_hand =
      phases.add<FindHandPhase>("find-hand", announce::kHoldHandOut, perception::Goal::LoadFreeHand,
                                &watchHandFromBeside, &besidePalm);
  const PhaseRef track_hand =
      phases.add<TrackPhase>("track-hand", announce::kSeeHandKeepStill,
                             perception::Goal::LoadFreeHand, &trackBesidePalm, find_hand);
  phases.add<ApproachPhase>("over-palm", perception::Goal::LoadFreeHand, &overPalm, true,
                            track_hand);
  phases.add<OntoPalmPhase>();
  phases.add<WaitTakePhase>();
  phases.add<ReleasePhase>(nullptr, true);
  phases.add<MovePhase>("back-off", nullptr, &backOff, &EngineSettings::leave_speed_m_s,
                        MovePhase::kRetreat | MovePhase::kNearHuman);
  phases.add<MovePhase>("home", announce::kGoingHome, &homePose,
                        &EngineSettings::transport_speed_m_s, MovePhase::kNone,
                        &PhaseTimeouts::home_s);
  phases.check();
  return phases;
}

}  // namespace handover::task
