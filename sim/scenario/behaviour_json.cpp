#include "sim/scenario/behaviour_json.h"

#include <cstdio>

#include "sim/scenario/object_catalog.h"
#include "sim/scenario/scenario.h"

namespace handover::sim {

namespace {

using json::Node;
using json::Range;

const Range kNonNegative = Range::atLeast(0.0);
const Range kPositive = Range::above(0.0);
const Range kCoordinate = Range::between(-2.0, 3.0);
const Range kOffset = Range::between(-1.0, 1.0);

/// Throws unless `palm` is within reach; the message gives the distance so the author can fix it.
void requireReachable(const Node& n, std::string_view key, const Eigen::Vector3d& palm,
                      const Reacher& who) {
  const double d = human::distanceFromShoulder(palm, who.arm, who.shoulder_height_m);
  if (d <= human::kMaxReach_m && d >= human::kMinReach_m)
    return;
  char text[200];
  std::snprintf(text, sizeof text,
                "palm target (%.3f, %.3f, %.3f) is %.3f m from the %s shoulder; reachable is "
                "%.2f … %.2f m",
                palm.x(), palm.y(), palm.z(), d, who.arm == Arm::Right ? "right" : "left",
                human::kMinReach_m, human::kMaxReach_m);
  n.fail(key, text);
}

/// An optional start time must fall inside the episode, or the behaviour never shows.
double startTime(Node& n, std::string_view key, double fallback, double duration_s) {
  const double t = n.number(key, kNonNegative, fallback);
  if (t >= duration_s)
    n.failExpected(key, "a time before the end of the episode (duration_s)");
  return t;
}

HoldOutParams parseHoldOut(Node& n, const Reacher& who) {
  HoldOutParams p;
  p.palm_human = n.vector3("palm_m", kCoordinate, human::mirrored(p.palm_human, who.arm));
  requireReachable(n, "palm_m", p.palm_human, who);
  p.speed_mps = n.number("speed_mps", Range::between(0.05, 1.5), p.speed_mps);
  p.tremor_m = n.number("tremor_m", Range::between(0.0, 0.005), p.tremor_m);
  n.finish();
  return p;
}

WanderParams parseWander(Node& n, double duration_s) {
  WanderParams p;
  p.radius_m = n.number("radius_m", Range::between(0.0, 0.25), p.radius_m);
  p.speed_mps = n.number("speed_mps", Range::between(0.05, 1.0), p.speed_mps);
  p.wrong_way_probability =
      n.number("wrong_way_probability", Range::between(0.0, 1.0), p.wrong_way_probability);
  p.dwell_min_s = n.number("dwell_min_s", Range::between(0.05, 10.0), p.dwell_min_s);
  p.dwell_max_s = n.number("dwell_max_s", Range::between(0.05, 10.0), p.dwell_max_s);
  if (p.dwell_max_s < p.dwell_min_s)
    n.failExpected("dwell_max_s", "a number ≥ dwell_min_s");
  p.settle_at_s = startTime(n, "settle_at_s", p.settle_at_s, duration_s);
  n.finish();
  return p;
}

JumpParams parseJump(Node& n, const Reacher& who, const HoldOutParams& hold, double duration_s) {
  JumpParams p;
  p.at_s = startTime(n, "at_s", p.at_s, duration_s);
  p.displacement_m =
      n.vector3("displacement_m", kOffset, human::mirrored(p.displacement_m, who.arm));
  requireReachable(n, "displacement_m", hold.palm_human + p.displacement_m, who);
  p.speed_mps = n.number("speed_mps", Range::between(0.1, 3.0), p.speed_mps);
  n.finish();
  return p;
}

DistractedParams parseDistracted(Node& n, const Reacher& who, double duration_s) {
  DistractedParams p;
  p.at_s = startTime(n, "at_s", p.at_s, duration_s);
  p.duration_s = n.number("duration_s", kPositive, p.duration_s);
  p.head_yaw_rad = n.number("head_yaw_rad", Range::between(-1.6, 1.6), p.head_yaw_rad);
  p.lowered_palm_human =
      n.vector3("lowered_palm_m", kCoordinate, human::mirrored(p.lowered_palm_human, who.arm));
  requireReachable(n, "lowered_palm_m", p.lowered_palm_human, who);
  p.speed_mps = n.number("speed_mps", Range::between(0.05, 1.5), p.speed_mps);
  n.finish();
  return p;
}

HiddenParams parseHidden(Node& n, double duration_s) {
  HiddenParams p;
  p.at_s = startTime(n, "at_s", p.at_s, duration_s);
  p.duration_s = n.number("duration_s", kPositive, p.duration_s);
  p.speed_mps = n.number("speed_mps", Range::between(0.1, 1.5), p.speed_mps);
  p.after_robot_looks = n.boolean("after_robot_looks", p.after_robot_looks);
  n.finish();
  return p;
}

LeanParams parseLean(Node& n, double duration_s) {
  LeanParams p;
  p.at_s = startTime(n, "at_s", p.at_s, duration_s);
  // 0.4 m is about as far as a standing person leans without stepping.
  p.lean_m = n.number("lean_m", Range::between(0.0, 0.4), p.lean_m);
  p.ramp_s = n.number("ramp_s", Range::between(0.1, 10.0), p.ramp_s);
  n.finish();
  return p;
}

DriveParams parseDrive(Node& n, const Reacher& who, const HoldOutParams& hold) {
  DriveParams p;
  p.start_after_s = n.number("start_after_s", kNonNegative, p.start_after_s);
  if (n.has("path")) {
    p.path.clear();
    double previous_t = 0.0;
    for (Node& w : n.objects("path")) {
      DriveParams::Waypoint wp{};
      wp.t_s = w.number("t_s", Range::above(previous_t));
      wp.offset_m = w.vector3("offset_m", kOffset);
      requireReachable(w, "offset_m", hold.palm_human + wp.offset_m, who);
      w.finish();
      previous_t = wp.t_s;
      p.path.push_back(wp);
    }
    if (p.path.empty())
      n.failExpected("path", "at least one waypoint");
  } else {
    for (auto& wp : p.path)
      wp.offset_m = human::mirrored(wp.offset_m, who.arm);
  }
  p.speed_mps = n.number("speed_mps", Range::between(0.05, 1.5), p.speed_mps);
  n.finish();
  return p;
}

GiveParams parseGive(Node& n) {
  GiveParams p;
  p.release = n.choice<ReleasePolicy>(
      "release", {{"after-delay", ReleasePolicy::AfterDelay}, {"never", ReleasePolicy::Never}},
      p.release);
  if (p.release == ReleasePolicy::Never) {
    if (n.has("delay_s"))
      n.fail("delay_s", "only with release \"after-delay\"");
  } else {
    p.delay_s = n.number("delay_s", kNonNegative, p.delay_s);
  }
  p.grip_threshold_n = n.number("grip_threshold_n", Range::between(0.5, 50.0), p.grip_threshold_n);
  p.fingers_across_grasp_area = n.boolean("fingers_across_grasp_area", p.fingers_across_grasp_area);
  p.withdraw_after_s = n.number("withdraw_after_s", kNonNegative, p.withdraw_after_s);
  n.finish();
  return p;
}

ReceiveParams parseReceive(Node& n, const Reacher& who, const HoldOutParams& hold) {
  ReceiveParams p;
  p.closes = n.boolean("closes", p.closes);
  p.reaction_s = n.number("reaction_s", Range::between(0.0, 5.0), p.reaction_s);
  p.pull_peak_n = n.number("pull_peak_n", Range::between(0.0, 60.0), p.pull_peak_n);
  p.pull_ramp_s = n.number("pull_ramp_s", Range::between(0.01, 10.0), p.pull_ramp_s);
  const Eigen::Vector3d dir = n.vector3("pull_direction", kOffset, p.pull_direction);
  if (dir.norm() < 1e-6)
    n.failExpected("pull_direction", "a non-zero direction");
  p.pull_direction = dir.normalized();
  p.take_back_m = n.number("take_back_m", Range::between(0.0, 0.4), p.take_back_m);
  requireReachable(n, "take_back_m", hold.palm_human + p.take_back_m * p.pull_direction, who);
  n.finish();
  return p;
}

PointParams parsePoint(Node& n, double duration_s) {
  PointParams p;
  p.object = n.string("object", "");
  if (!p.object.empty() && findObject(loadObjectCatalog(), p.object) == nullptr)
    n.failExpected("object", "an id or name from " + (resourceDir() / "objects.json").string());
  // 002 Table 1 sweeps θ over 180–190°; beyond ±20° nobody would call it pointing at it.
  p.inclination_deg = n.number("inclination_deg", Range::between(160.0, 200.0), p.inclination_deg);
  // Nearer than 6 cm the finger would touch the object; beyond 30 cm the hand is out of reach.
  p.distance_m = n.number("distance_m", Range::between(0.06, 0.30), p.distance_m);
  p.slope_deg = n.number("slope_deg", Range::between(-30.0, 60.0), p.slope_deg);
  p.aim_sd_deg = n.number("aim_sd_deg", Range::between(0.0, 10.0), p.aim_sd_deg);
  p.at_s = startTime(n, "at_s", p.at_s, duration_s);
  p.duration_s = n.number("duration_s", kPositive, p.duration_s);
  p.speed_mps = n.number("speed_mps", Range::between(0.05, 1.5), p.speed_mps);
  n.finish();
  return p;
}

}  // namespace

BehaviourParams parseBehaviour(Node& n, Task task, const Reacher& who, double duration_s) {
  BehaviourParams b;
  if (auto h = n.optionalObject("hold_out")) {
    b.hold_out = parseHoldOut(*h, who);
  } else {
    b.hold_out.palm_human = human::mirrored(b.hold_out.palm_human, who.arm);
  }
  if (auto g = n.optionalObject("give"))
    b.give = parseGive(*g);
  if (auto r = n.optionalObject("receive"))
    b.receive = parseReceive(*r, who, b.hold_out);
  if (task == Task::FromHuman && !b.give)
    n.fail("give", "missing (required for task from-human)");
  if (task == Task::FromHuman && b.receive)
    n.fail("receive", "only for task to-human");
  if (task == Task::ToHuman && !b.receive)
    n.fail("receive", "missing (required for task to-human)");
  if (task == Task::ToHuman && b.give)
    n.fail("give", "only for task from-human");
  if (auto w = n.optionalObject("wander"))
    b.wander = parseWander(*w, duration_s);
  if (auto j = n.optionalObject("jump"))
    b.jump = parseJump(*j, who, b.hold_out, duration_s);
  if (auto d = n.optionalObject("distracted"))
    b.distracted = parseDistracted(*d, who, duration_s);
  if (auto h = n.optionalObject("hidden"))
    b.hidden = parseHidden(*h, duration_s);
  if (auto l = n.optionalObject("lean"))
    b.lean = parseLean(*l, duration_s);
  if (auto d = n.optionalObject("drive")) {
    if (task != Task::FromHuman)
      n.fail("drive", "only for task from-human (the giver drives)");
    b.drive = parseDrive(*d, who, b.hold_out);
  }
  if (auto p = n.optionalObject("point")) {
    if (task != Task::ToHuman)
      n.fail("point", "only for task to-human (the human points at what it wants)");
    b.point = parsePoint(*p, duration_s);
  }
  n.finish();
  return b;
}

}  // namespace handover::sim
