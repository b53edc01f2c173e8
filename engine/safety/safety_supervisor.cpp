#include "engine/safety/safety_supervisor.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>

#include "engine/safety/separation_scale.h"

namespace handover::safety {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Reasons are short sentences; the verdict's string reserves this much once so that writing
/// one every cycle never allocates.
constexpr std::size_t kReasonCapacity = 256;

bool finite(const Eigen::Vector3d& v) {
  return v.allFinite();
}

/// The unit direction toward the human: the one given, else tcp → target, else zero (unknown).
Eigen::Vector3d towardHuman(const SafetyInputs& in) {
  Eigen::Vector3d u = in.u_world_toward_human;
  if ((!finite(u) || u.norm() < 1e-9) && in.p_world_target && finite(*in.p_world_target) &&
      finite(in.p_world_tcp)) {
    u = *in.p_world_target - in.p_world_tcp;
  }
  const double n = finite(u) ? u.norm() : 0.0;
  return n > 1e-9 ? Eigen::Vector3d(u / n) : Eigen::Vector3d::Zero();
}

/// "Moving toward the human" (000 §3D: SF_force matters "especially when the robot is moving
/// toward the human"): any positive component of the commanded velocity toward them. With
/// the direction unknown, any motion counts; a non-finite command counts too.
bool movingToward(const Eigen::Vector3d& v, const Eigen::Vector3d& u) {
  if (!finite(v)) {
    return true;
  }
  if (u.isZero()) {
    return !v.isZero();
  }
  return v.dot(u) > 0.0;
}

}  // namespace

SafetySupervisor::SafetySupervisor(const SafetySettings& settings) {
  CheckedSettings checked = checkSettings(settings);
  settings_ = checked.settings;
  notes_ = std::move(checked.notes);
  verdict_.reason.reserve(kReasonCapacity);
  reset();
}

void SafetySupervisor::reset() {
  verdict_.trip = Trip::None;
  verdict_.speed_scale = 0.0;  // nothing moves before the first evaluation
  verdict_.forbid_close = true;
  verdict_.retreat_allowed = false;
  verdict_.relief_allowed = false;
  say("not evaluated yet");
  armed_ = false;
}

int SafetySupervisor::totalTrips() const {
  int n = 0;
  for (int c : trip_counts_) {
    n += c;
  }
  return n;
}

void SafetySupervisor::say(const char* fmt, ...) {
  char buf[kReasonCapacity];
  va_list args;
  va_start(args, fmt);
  const int n = std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  const std::size_t len = n < 0 ? 0 : std::min(static_cast<std::size_t>(n), sizeof buf - 1);
  verdict_.reason.assign(buf, len);  // within the reserved capacity: no allocation
}

void SafetySupervisor::latch(Trip trip) {
  verdict_.trip = trip;
  ++trip_counts_[static_cast<int>(trip)];
}

Trip SafetySupervisor::firstFailure(const SafetyInputs& in, double body_distance_m,
                                    bool body_invalid) {
  const SafetySettings& s = settings_;
  const double now = in.now_s;

  // Link first: without a fresh state nothing else is known to be true of the robot.
  const double silent_s = now - last_answer_s_;
  if (silent_s > s.state_stale_s) {
    say("robot link silent for %.3f s > %.3f s", silent_s, s.state_stale_s);
    return Trip::LinkLost;
  }
  const double state_ref_s =
      in.state_stamp_s ? std::max(*in.state_stamp_s, armed_at_s_) : armed_at_s_;
  const double state_age_s = now - state_ref_s;
  if (!in.state_stamp_s && state_age_s > s.state_stale_s) {
    say("no robot state for %.3f s > %.3f s", state_age_s, s.state_stale_s);
    return Trip::StaleState;
  }
  if (state_age_s > s.state_stale_s) {
    say("robot state %.3f s old > %.3f s", state_age_s, s.state_stale_s);
    return Trip::StaleState;
  }
  if (in.state_stamp_s && *in.state_stamp_s - now > s.state_stale_s) {
    say("robot state stamped %.3f s ahead of the engine clock (> %.3f s)", *in.state_stamp_s - now,
        s.state_stale_s);
    return Trip::StaleState;
  }

  // SF_force (000 §3D): contact happens now, so it is judged before what vision saw.
  if (in.sensor_saturated) {
    say("wrist sensor saturated: the force is not known (SF_force)");
    return Trip::Force;
  }
  if (!std::isfinite(verdict_.force_n)) {
    say("wrist force is not a number (SF_force)");
    return Trip::Force;
  }
  if (verdict_.force_n > kHandContactCeilingN) {
    say("wrist force %.1f N > %.0f N, the ISO/TS 15066 hand limit (SF_force)", verdict_.force_n,
        kHandContactCeilingN);
    return Trip::Force;
  }
  if (verdict_.force_n > verdict_.force_limit_n) {
    const char* motion = verdict_.moving_toward_human ? "while moving toward the human"
                         : in.expect_contact          ? "in a phase expecting contact"
                                                      : "in free motion";
    say("wrist force %.1f N > %.0f N %s (SF_force)", verdict_.force_n, verdict_.force_limit_n,
        motion);
    return Trip::Force;
  }

  // SF_body (000 §3D): a body point outside the handover zone too close to the camera.
  if (body_invalid) {
    say("nearest body point is not a finite position (SF_body)");
    return Trip::Body;
  }
  if (verdict_.body_base_distance_m < s.body_limit_from_base_m) {
    // Where the point is, so that a log tells a person in the workspace from a misread.
    const Eigen::Vector3d& p_body = *in.p_world_nearest_body;
    say("body point (%.3f, %.3f, %.3f) m, %.3f m from the robot base axis < %.3f m: inside the "
        "workspace (SF_body)",
        p_body.x(), p_body.y(), p_body.z(), verdict_.body_base_distance_m,
        s.body_limit_from_base_m);
    return Trip::Body;
  }
  // The camera limit only while the robot closes on the body (SafetySettings::
  // body_closing_speed_m_s): holding still or moving away, it does not run into it.
  if (!in.near_human && body_distance_m < s.body_limit_from_camera_m &&
      !(verdict_.body_closing_speed_m_s <= s.body_closing_speed_m_s)) {
    say("body point %.3f m from the camera < %.3f m, the robot closing on it at %.3f m/s "
        "(SF_body)",
        body_distance_m, s.body_limit_from_camera_m, verdict_.body_closing_speed_m_s);
    return Trip::Body;
  }

  // SF_hand (000 §3D): never close on the fingers.
  if (in.about_to_close && in.fingers_in_grasp_area.value_or(false)) {
    say("fingers across the grasp area while about to close (SF_hand)");
    return Trip::Hand;
  }

  // Frames: without them SF_body and SF_hand are blind.
  const double frame_ref_s =
      in.percept_stamp_s ? std::max(*in.percept_stamp_s, armed_at_s_) : armed_at_s_;
  const double frame_age_s = now - frame_ref_s;
  if (frame_age_s > s.frame_stale_s) {
    say("no usable camera frame for %.3f s > %.3f s: SF_body and SF_hand are blind", frame_age_s,
        s.frame_stale_s);
    return Trip::VisionLost;
  }

  // 004 §VI-A: "if the hand is not recognized for a specific amount of time, the servoing loop
  // is aborted".
  if (in.needs_target && !in.target_seen) {
    const double seen_ref_s =
        in.target_last_seen_s ? std::max(*in.target_last_seen_s, armed_at_s_) : armed_at_s_;
    const double unseen_s = now - seen_ref_s;
    if (unseen_s > s.vision_loss_timeout_s) {
      say("target not seen for %.3f s > %.3f s (004 §VI-A)", unseen_s, s.vision_loss_timeout_s);
      return Trip::VisionLost;
    }
  }
  return Trip::None;
}

const SafetyVerdict& SafetySupervisor::evaluate(const SafetyInputs& in) {
  const SafetySettings& s = settings_;
  const double now = in.now_s;
  ++verdict_.cycle;
  if (!armed_) {
    armed_ = true;
    armed_at_s_ = now;
    last_answer_s_ = now;
  }
  if (in.link_answered) {
    last_answer_s_ = now;
  }

  // Measurements, made every cycle (also while latched) for the log and the guard.
  const Eigen::Vector3d u = towardHuman(in);
  verdict_.u_world_toward_human = u;
  verdict_.moving_toward_human = movingToward(in.v_world_tcp_commanded, u);
  verdict_.force_n =
      finite(in.f_world_tool) ? in.f_world_tool.norm() : std::numeric_limits<double>::quiet_NaN();
  verdict_.f_world = finite(in.f_world_tool)
                         ? in.f_world_tool
                         : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  verdict_.force_limit_n = verdict_.moving_toward_human ? s.force_limit_toward_human_n
                           : in.expect_contact          ? s.force_limit_contact_n
                                                        : s.force_limit_free_n;
  double body_distance_m = kInf;
  double body_base_distance_m = kInf;
  double body_closing_speed_m_s = 0.0;
  bool body_invalid = false;
  if (in.p_world_nearest_body) {
    const Eigen::Vector3d& p_body = *in.p_world_nearest_body;
    if (!finite(p_body) || !finite(in.p_world_camera)) {
      body_invalid = true;
    } else {
      // The handover zone (a sphere about the target) is the handover itself, while the phase
      // works there; anywhere else a body point is an intrusion.
      const bool in_zone = in.near_human && in.p_world_target && finite(*in.p_world_target) &&
                           (p_body - *in.p_world_target).norm() < s.handover_zone_radius_m;
      if (!in_zone) {
        body_distance_m = (p_body - in.p_world_camera).norm();
        body_base_distance_m = p_body.head<2>().norm();  // world origin = robot base
        // How fast the commanded motion closes on the point (NaN for a non-finite command:
        // not known to be away, so it counts as closing).
        if (body_distance_m > 1e-9)
          body_closing_speed_m_s =
              finite(in.v_world_tcp_commanded)
                  ? in.v_world_tcp_commanded.dot((p_body - in.p_world_camera) / body_distance_m)
                  : std::numeric_limits<double>::quiet_NaN();
      }
    }
  }
  verdict_.body_distance_m = body_distance_m;
  verdict_.body_base_distance_m = body_base_distance_m;
  verdict_.body_closing_speed_m_s = body_closing_speed_m_s;

  if (verdict_.trip == Trip::None) {
    const Trip trip = firstFailure(in, body_distance_m, body_invalid);
    if (trip != Trip::None) {
      latch(trip);
    }
  }

  if (verdict_.trip != Trip::None) {
    // Latched: the reason stays the one of the moment it tripped.
    verdict_.speed_scale = 0.0;
    verdict_.forbid_close = true;
    // Away is known only with a direction, and only while the link still gives fresh states.
    const bool link_fresh = now - last_answer_s_ <= s.state_stale_s;
    verdict_.retreat_allowed = tripAllowsRetreat(verdict_.trip) && link_fresh && !u.isZero();
    verdict_.relief_allowed = verdict_.trip == Trip::Force && link_fresh && !in.sensor_saturated &&
                              std::isfinite(verdict_.force_n);
    return verdict_;
  }

  verdict_.retreat_allowed = false;
  verdict_.relief_allowed = false;
  const double separation_scale = separationSpeedScale(
      body_distance_m, s.separation_stop_m, s.separation_full_speed_m, s.separation_min_scale);
  const bool unseen = in.needs_target && !in.target_seen;
  const double vision_scale = unseen ? s.degraded_speed_scale : 1.0;
  verdict_.speed_scale = std::min(separation_scale, vision_scale);
  const bool fingers_across = in.fingers_in_grasp_area.value_or(false);
  const bool fingers_unknown = !in.fingers_in_grasp_area.has_value();
  verdict_.forbid_close =
      fingers_across || (fingers_unknown && s.forbid_close_when_fingers_unknown);

  if (fingers_across) {
    say("fingers across the grasp area: closing forbidden (SF_hand)");
  } else if (unseen && vision_scale <= separation_scale) {
    say("target not seen: speed x%.2f until it is seen again or %.1f s pass (004 §VI-A)",
        vision_scale, s.vision_loss_timeout_s);
  } else if (separation_scale < 1.0) {
    say("body %.3f m from the camera: speed x%.2f (speed and separation)", body_distance_m,
        separation_scale);
  } else if (verdict_.forbid_close) {
    say("fingers in the grasp area unknown: closing forbidden (SF_hand)");
  } else {
    verdict_.reason.clear();
  }
  return verdict_;
}

}  // namespace handover::safety
