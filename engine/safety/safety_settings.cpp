#include "engine/safety/safety_settings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace handover::safety {
namespace {

template <typename... Args>
std::string format(const char* fmt, Args... args) {
  char buf[240];
  const int n = std::snprintf(buf, sizeof buf, fmt, args...);
  return std::string(buf, n > 0 ? std::min(static_cast<std::size_t>(n), sizeof buf - 1) : 0);
}

/// Non-finite or non-positive → the default; above `ceiling` → the ceiling, saying why.
void positiveAtMost(double& value, double fallback, double ceiling, const char* name,
                    const char* unit, const char* why, std::vector<std::string>& notes) {
  if (!std::isfinite(value) || value <= 0.0) {
    notes.push_back(format("%s %g %s is not positive: using the default %g %s", name, value, unit,
                           fallback, unit));
    value = fallback;
  }
  if (value > ceiling) {
    notes.push_back(
        format("%s %g %s clamped to %g %s (%s)", name, value, unit, ceiling, unit, why));
    value = ceiling;
  }
}

void inUnitRange(double& value, double fallback, const char* name,
                 std::vector<std::string>& notes) {
  if (!std::isfinite(value) || value < 0.0 || value > 1.0) {
    notes.push_back(format("%s %g is not in [0, 1]: using the default %g", name, value, fallback));
    value = fallback;
  }
}

}  // namespace

CheckedSettings checkSettings(const SafetySettings& wanted) {
  const SafetySettings defaults;
  CheckedSettings out{wanted, {}};
  SafetySettings& s = out.settings;
  auto& notes = out.notes;
  const char* iso = "the ISO/TS 15066 quasi-static contact limit for hand and fingers";
  const char* sane = "beyond any sensible value";

  positiveAtMost(s.force_limit_toward_human_n, defaults.force_limit_toward_human_n,
                 kHandContactCeilingN, "force_limit_toward_human_n", "N", iso, notes);
  positiveAtMost(s.force_limit_free_n, defaults.force_limit_free_n, kHandContactCeilingN,
                 "force_limit_free_n", "N", iso, notes);
  positiveAtMost(s.force_limit_contact_n, defaults.force_limit_contact_n, kHandContactCeilingN,
                 "force_limit_contact_n", "N", iso, notes);
  positiveAtMost(s.force_relief_until_n, defaults.force_relief_until_n,
                 std::min(s.force_limit_free_n, s.force_limit_toward_human_n),
                 "force_relief_until_n", "N", "the SF_force limits: relief ends below them", notes);

  positiveAtMost(s.body_limit_from_camera_m, defaults.body_limit_from_camera_m, 10.0,
                 "body_limit_from_camera_m", "m", sane, notes);
  if (s.body_limit_from_camera_m < kMinBodyLimitM) {
    notes.push_back(
        format("body_limit_from_camera_m %g m raised to %g m (the Kinect gives no "
               "depth below %g m: a lower limit could never trip)",
               s.body_limit_from_camera_m, kMinBodyLimitM, kKinectMinDepthM));
    s.body_limit_from_camera_m = kMinBodyLimitM;
  }
  // Zero is valid (any approach at all trips); a fast one would let the robot drive into a
  // body slowly: at most 5 cm/s (a stop from it covers ~5 mm, inside the limit's 2 cm margin).
  if (!std::isfinite(s.body_closing_speed_m_s) || s.body_closing_speed_m_s < 0.0) {
    notes.push_back(format("body_closing_speed_m_s %g m/s is not a speed: using the default %g m/s",
                           s.body_closing_speed_m_s, defaults.body_closing_speed_m_s));
    s.body_closing_speed_m_s = defaults.body_closing_speed_m_s;
  }
  if (s.body_closing_speed_m_s > kMaxBodyClosingSpeedMS) {
    notes.push_back(
        format("body_closing_speed_m_s %g m/s clamped to %g m/s (a slower approach "
               "onto a body must still trip)",
               s.body_closing_speed_m_s, kMaxBodyClosingSpeedMS));
    s.body_closing_speed_m_s = kMaxBodyClosingSpeedMS;
  }
  positiveAtMost(s.body_limit_from_base_m, defaults.body_limit_from_base_m, 3.0,
                 "body_limit_from_base_m", "m", sane, notes);
  // Zero is a valid radius (no zone). Wider than 0.30 m would hide the torso behind the hand.
  if (!std::isfinite(s.handover_zone_radius_m) || s.handover_zone_radius_m < 0.0) {
    notes.push_back(format("handover_zone_radius_m %g m is not a distance: using the default %g m",
                           s.handover_zone_radius_m, defaults.handover_zone_radius_m));
    s.handover_zone_radius_m = defaults.handover_zone_radius_m;
  }
  if (s.handover_zone_radius_m > kMaxHandoverZoneRadiusM) {
    notes.push_back(
        format("handover_zone_radius_m %g m clamped to %g m (a wider zone would "
               "exclude the torso from SF_body)",
               s.handover_zone_radius_m, kMaxHandoverZoneRadiusM));
    s.handover_zone_radius_m = kMaxHandoverZoneRadiusM;
  }

  positiveAtMost(s.vision_loss_timeout_s, defaults.vision_loss_timeout_s, 10.0,
                 "vision_loss_timeout_s", "s", sane, notes);
  positiveAtMost(s.state_stale_s, defaults.state_stale_s, 1.0, "state_stale_s", "s", sane, notes);
  positiveAtMost(s.frame_stale_s, defaults.frame_stale_s, 5.0, "frame_stale_s", "s", sane, notes);
  inUnitRange(s.degraded_speed_scale, defaults.degraded_speed_scale, "degraded_speed_scale", notes);
  inUnitRange(s.separation_min_scale, defaults.separation_min_scale, "separation_min_scale", notes);

  positiveAtMost(s.separation_stop_m, defaults.separation_stop_m, 10.0, "separation_stop_m", "m",
                 sane, notes);
  positiveAtMost(s.separation_full_speed_m, defaults.separation_full_speed_m, 10.0,
                 "separation_full_speed_m", "m", sane, notes);
  if (s.separation_full_speed_m < s.separation_stop_m) {
    notes.push_back(format("separation_full_speed_m %g m raised to separation_stop_m %g m",
                           s.separation_full_speed_m, s.separation_stop_m));
    s.separation_full_speed_m = s.separation_stop_m;
  }
  return out;
}

}  // namespace handover::safety
