// To the human (000 Fig. 3): look at the table → approach the object → grasp it from the surface
// (000 §3B) → lift → find the load-free hand → track it → over the palm → onto the palm → wait
// until the human takes it (pull or tap) → release → back off → home.

#include <algorithm>
#include <cmath>

#include "engine/control/admittance.h"
#include "engine/control/tap_detector.h"
#include "engine/task/announcements.h"
#include "engine/task/phases.h"
#include "engine/task/phases_common.h"

namespace handover::task {
namespace {

/// Looks at the table from above its near edge, the tool pitched down (a tool pointing
/// straight down runs the RX90's wrist into J5's limit).
Eigen::Isometry3d tableView(const PhaseContext& ctx, const PhaseInputs&) {
  const Eigen::Vector3d look_at(0.50, 0.62, ctx.settings.table_top_z_m);
  const Eigen::Vector3d p_tcp(0.30, 0.18, ctx.settings.table_top_z_m + 0.40);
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
  Eigen::Vector3d p = p_grasp + R.col(2) * (kGraspDepthM - standoff_m);
  p.z() += lift_m;
  return makePose(R, p);
}

/// The gripper body's underside below the tool axis (the engine's drawing of its gripper, as
/// sim/physics/arm_geometry.cpp builds it: an 8 cm-tall body): the lowest part ahead of the
/// wrist sensor, what touches an object's top. (Touching with the closed pads instead, which
/// lie on the axis, read the top 6.3 mm low even with the exact arm model.)
constexpr double kBodyBelowAxisM = 0.04;
/// Touching the top, the tcp this far past the near face: the body (2.5–8.5 cm behind the tcp)
/// then lies over the object's first 4.5 cm and the wrist sensor behind it, which reaches 1 cm
/// lower, 1.5 cm clear in front of the near face. A sensor that struck the top's edge anyway
/// would read it 1 cm high.
constexpr double kTouchPastNearFaceM = 0.07;
/// The body's underside starts this far above the top seen from the table view (the arm
/// model's drift between that view and the pick measured up to 8.4 mm; vision's top ~1 cm).
constexpr double kTouchClearanceM = 0.03;
/// The last part of the way down to the top seen, and as far below it, is slow.
constexpr double kTouchSlowFromM = 0.015;
constexpr double kTouchSpeedM_s = 0.003;
/// A touch this far from the top seen is not the top (another object, the table).
constexpr double kTouchGateM = 0.02;

/// Above the table object, the tool level and turned toward it, the body's underside
/// kTouchClearanceM above its top.
Eigen::Isometry3d overObjectTop(const PhaseContext& ctx) {
  const Eigen::Vector3d p_grasp = ctx.board.p_world_object_pick;
  const Eigen::Matrix3d R = turnedTool(ctx.board.T_world_home.linear(), pickYaw(p_grasp));
  Eigen::Vector3d p = p_grasp + R.col(2) * kTouchPastNearFaceM;
  p.z() += vision::kGripBelowTopM + kBodyBelowAxisM + kTouchClearanceM;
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
    // Within 1 cm is near enough: the touch starts 3 cm above the top and the body covers
    // 4.5 cm of it.
    return reached(in.arm->T_world_tcp, out.T_world_goal, 0.01) ? PhaseResult::success()
                                                                : PhaseResult::running();
  }
};

/// Down onto the object's top until it bears on the gripper body, then up again. The grip's
/// height comes from where the top was touched, not from the table view: between that view
/// (tool pitched down, 0.4 m above the table) and the pick the arm model's error changes by up
/// to 8 mm vertically (natural-receiver, wandering-receiver in truth), and every millimetre of
/// it lands across the pads. Touched next to the pick pose the change is what is left. Slow
/// for the last 1.5 cm, and up again on the first step with 1 N over the free reading.
class TouchObjectPhase : public Phase {
 public:
  const char* name() const override { return "touch-object"; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.approach_s; }
  void onStart(PhaseContext&, const PhaseInputs& in) override {
    T_world_start_ = in.arm->T_world_tcp;
    goal_ = T_world_start_;
    goal_.translation().z() -= 2.0 * kTouchClearanceM;  // as far below the top seen as above
    start_fz_ = in.f_ext_world.z();
    rising_ = false;
  }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    if (!ctx.settings.touch_object_top)
      return PhaseResult::success();
    out.expect_contact = true;
    if (rising_) {  // clear of the top before to-object moves back
      poseNearTableObject(ctx, T_world_up_, 0.05, out);
      return reached(in.arm->T_world_tcp, T_world_up_, 0.005) ? PhaseResult::success()
                                                              : PhaseResult::running();
    }
    // Quick down to just above where the top could be, then slow: the arm's velocity loop
    // presses on as stiffly as the box is rigid. Struck at 2 cm/s the juice box pushed back
    // 29 N within one 4 ms step (SF_force's 25 N); at 3 mm/s, up on the first step, 11.3 N at
    // the peak (4 mm/s with the contact confirmed over two steps: 21.5 N).
    const double body_above_top_seen_m = in.arm->T_world_tcp.translation().z() -
                                         (T_world_start_.translation().z() - kTouchClearanceM);
    poseNearTableObject(ctx, goal_, body_above_top_seen_m > kTouchSlowFromM ? 0.02 : kTouchSpeedM_s,
                        out);
    // One step over 1 N is a contact (the force's noise is 0.02 N; nothing accelerates here).
    const bool contact = in.f_ext_world.z() - start_fz_ > 1.0;
    if (contact) {
      const double top_z = in.arm->T_world_tcp.translation().z() - kBodyBelowAxisM;
      const double pick_z = top_z - vision::kGripBelowTopM;
      if (std::abs(pick_z - ctx.board.p_world_object_pick.z()) <= kTouchGateM)
        ctx.board.p_world_object_pick.z() = pick_z;
    }
    if (contact || reached(in.arm->T_world_tcp, goal_, 0.004)) {
      // (Reached: nothing there as low as the top could be, the height seen is kept.)
      rising_ = true;
      T_world_up_ = in.arm->T_world_tcp;
      T_world_up_.translation().z() += 0.015;
    }
    return PhaseResult::running();
  }

 private:
  Eigen::Isometry3d T_world_start_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_up_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d goal_ = Eigen::Isometry3d::Identity();
  double start_fz_ = 0.0;
  bool rising_ = false;
};

/// In front of the object, level at the grip's height: back first at the height it is at (the
/// body's underside is only 3 cm over the top there), then down.
class ToObjectPhase : public Phase {
 public:
  const char* name() const override { return "to-object"; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.transport_s; }
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override {
    lift_m_ = ctx.settings.touch_object_top
                  ? std::max(0.0, in.arm->T_world_tcp.translation().z() -
                                      pickPose(ctx, kStandoffM, 0.0).translation().z())
                  : 0.0;  // straight from the table view
  }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    // Back at height first, a waypoint only: within 1 cm of it the body is behind the near
    // face, and down may begin.
    if (lift_m_ > 0.0 && reached(in.arm->T_world_tcp, pickPose(ctx, kStandoffM, lift_m_), 0.01))
      lift_m_ = 0.0;
    poseNearTableObject(ctx, pickPose(ctx, kStandoffM, lift_m_), ctx.settings.transport_speed_m_s,
                        out);
    if (lift_m_ > 0.0)
      return PhaseResult::running();
    return reached(in.arm->T_world_tcp, out.T_world_goal, 0.004) ? PhaseResult::success()
                                                                 : PhaseResult::running();
  }

 private:
  static constexpr double kStandoffM = 0.10;  // the fingertips 5.5 cm in front of the near face
  double lift_m_ = 0.0;
};

/// 000 §3B: "it will move 20 mm in z direction toward the object before establishing any
/// contact"; then contact is searched for by force. Here the tool axis is the approach (z):
/// the tcp goes in until the pads are around the object, and a push on the face ends it early.
class SurfaceGraspApproachPhase : public Phase {
 public:
  const char* name() const override { return "approach-object"; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.approach_s; }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    out.motion = PhaseCommand::Motion::Pose;
    out.T_world_goal = pickPose(ctx, 0.0, 0.0);
    out.max_speed_m_s = 0.05;
    out.gain_1_s = ctx.settings.approach_gain_1_s;
    out.expect_contact = true;
    out.about_to_close = true;
    const Eigen::Vector3d tool_z = in.arm->T_world_tcp.linear().col(2);
    const double push = -in.f_ext_world.head<3>().dot(tool_z);
    contact_s_ = push > 3.0 ? contact_s_ + in.dt_s : 0.0;
    if (contact_s_ > 0.02 ||
        reached(in.arm->T_world_tcp, out.T_world_goal, ctx.settings.arrive_tolerance_m))
      return PhaseResult::success();
    return PhaseResult::running();
  }

 private:
  double contact_s_ = 0.0;
};

/// Straight up from the table, clear of the other objects (the tallest stands 0.27 m).
Eigen::Isometry3d liftObject(const PhaseContext& ctx, const PhaseInputs&) {
  return pickPose(ctx, 0.05, 0.33);
}

/// The palm goes under the object's centre, its surface 1 cm below the object's bottom.
Eigen::Vector3d overPalm(const PhaseContext& ctx, const PhaseInputs&) {
  const Eigen::Matrix3d& R = ctx.board.T_world_home.linear();
  const HeldObjectOffsets held = heldObjectOffsets(ctx.task.object.size_m);
  // The tracked hand point is the palm's middle, ~1.5 cm under its surface.
  return -R.col(2) * held.ahead_m + Eigen::Vector3d(0, 0, held.below_m + 0.015 + 0.03);
}

/// The held object fills the lower middle of the eye-in-hand view (the juice box: rows 245–480
/// and columns 180–460 of 640 × 480, measured on natural-receiver's frames): a palm held out
/// below the camera, where the approach from above needs it, hides behind it. So the palm is
/// watched and tracked from beside it: the tcp 17 cm aside along the image's x, level with the
/// palm, puts it at column ~100 and row ~345, clear of the object. The approach then rises to
/// the over-palm height there, at the tracking distance, and goes in level (ApproachPhase), so
/// the object never passes under or through the fingers.
constexpr double kBesidePalmM = 0.17;

/// The camera's x (image right) in the world, level, at the tool's home orientation.
Eigen::Vector3d imageRightInWorld(const PhaseContext& ctx) {
  const control::ArmModel& model = ctx.model;
  const Eigen::Matrix3d R_tool_camera =
      (model.T_flange_tcp.inverse() * model.T_flange_camera).linear();
  Eigen::Vector3d x = ctx.board.T_world_home.linear() * R_tool_camera.col(0);
  x.z() = 0.0;
  return x.normalized();
}

Eigen::Vector3d trackBesidePalm(const PhaseContext& ctx, const PhaseInputs&) {
  return kBesidePalmM * imageRightInWorld(ctx);
}

/// The watch pose as low as a palm is held out (0.8 m) and as far aside.
Eigen::Isometry3d watchHandFromBeside(const PhaseContext& ctx, const PhaseInputs& in) {
  Eigen::Isometry3d T = watchPose(ctx, in);
  T.translation() += kBesidePalmM * imageRightInWorld(ctx);
  T.translation().z() = 0.80;
  return T;
}

/// From the table to the human high and from behind: the held object must not sweep through
/// the space where the human's hand is waiting.
Eigen::Isometry3d highWaypoint(const PhaseContext& ctx, const PhaseInputs&) {
  return makePose(ctx.board.T_world_home.linear(), Eigen::Vector3d(0.40, 0.05, 1.05));
}

/// Lowers the object onto the palm until the palm bears it: the upward force grows by 1 N
/// over what it was in the air (the object's weight leaves the gripper), or the human already
/// pulls on it. Down by at most 10 cm: the over-palm pose leaves 1 cm under the object, and
/// the palm's height is known only as well as vision measured it (the skin palm point seen
/// from level: ~4 cm high in natural-receiver).
class OntoPalmPhase : public Phase {
 public:
  const char* name() const override { return "onto-palm"; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.approach_s; }
  void onStart(PhaseContext&, const PhaseInputs& in) override {
    goal_ = in.arm->T_world_tcp;
    goal_.translation().z() -= 0.10;
    start_f_ = in.f_ext_world.head<3>();
    contact_s_ = 0.0;
  }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    out.motion = PhaseCommand::Motion::Pose;
    out.T_world_goal = goal_;
    out.max_speed_m_s = 0.03;
    out.near_human = true;
    out.expect_contact = true;
    const Eigen::Vector3d df = in.f_ext_world.head<3>() - start_f_;
    const double pull = df.dot(ctx.board.T_world_home.linear().col(2));
    contact_s_ = df.z() > 1.0 || pull > ctx.settings.release_pull_n ? contact_s_ + in.dt_s : 0.0;
    if (contact_s_ > 0.02 || reached(in.arm->T_world_tcp, goal_, 0.004))
      return PhaseResult::success();
    return PhaseResult::running();
  }

 private:
  Eigen::Isometry3d goal_;
  Eigen::Vector3d start_f_ = Eigen::Vector3d::Zero();
  double contact_s_ = 0.0;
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
    a.damping_ns_m *= 3.0;  // follow the taking hand only slowly: it must feel the object
    admittance_ = control::Admittance(a);
    control::PullReleaseSettings pull;
    pull.pull_force_n = ctx.settings.release_pull_n;
    pull.pull_direction_world = ctx.board.T_world_home.linear().col(2);
    pull_ = control::PullRelease(pull);
    tap_ = control::TapDetector(ctx.settings.tap);
    release_on_tap_ = ctx.settings.release_on_tap;
  }
  PhaseResult onRunning(PhaseContext&, const PhaseInputs& in, PhaseCommand& out) override {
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
    if (in.in_phase_s < 0.5) {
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

Eigen::Isometry3d backOff(const PhaseContext&, const PhaseInputs& in) {
  Eigen::Isometry3d T = in.arm->T_world_tcp;
  T.translation() -= T.linear().col(2) * 0.15;
  T.translation().z() += 0.05;
  return T;
}

}  // namespace

PhaseList toHumanPhases() {
  PhaseList phases;
  // Home faces the person: raising from it is a move in front of the human.
  phases.add<MovePhase>("raise", nullptr, &raisedHome, 0.25, MovePhase::kNearHuman);
  phases.add<FindTargetPhase>("find-object", announce::kLookingForObject,
                              perception::Goal::SurfaceObject, &tableView);
  phases.add<OverObjectPhase>();
  phases.add<TouchObjectPhase>();
  phases.add<ToObjectPhase>();
  phases.add<SurfaceGraspApproachPhase>();
  phases.add<ClosePhase>(false, perception::Goal::SurfaceObject, std::nullopt);
  phases.add<MovePhase>("lift", announce::kBringingIt, &liftObject, 0.15);
  // High and from behind: straight from the table to the watch pose folds the elbow into J3's
  // limit and sweeps the object past the waiting hand.
  phases.add<MovePhase>("to-human", nullptr, &highWaypoint, 0.25);
  const PhaseRef find_hand =
      phases.add<FindTargetPhase>("find-hand", announce::kHoldHandOut,
                                  perception::Goal::LoadFreeHand, &watchHandFromBeside,
                                  &trackBesidePalm);
  const PhaseRef track_hand =
      phases.add<TrackPhase>("track-hand", announce::kSeeHandKeepStill,
                             perception::Goal::LoadFreeHand, &trackBesidePalm, find_hand);
  phases.add<ApproachPhase>("over-palm", perception::Goal::LoadFreeHand, &overPalm, true,
                            track_hand);
  phases.add<OntoPalmPhase>();
  phases.add<WaitTakePhase>();
  phases.add<ReleasePhase>(nullptr, true);
  phases.add<MovePhase>("back-off", nullptr, &backOff, 0.15,
                        MovePhase::kRetreat | MovePhase::kNearHuman);
  phases.add<MovePhase>("home", announce::kGoingHome, &homePose, 0.25);
  phases.check();
  return phases;
}

}  // namespace handover::task
