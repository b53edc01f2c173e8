#include "engine/control/step_zones.h"

#include <algorithm>
#include <cmath>

namespace handover::control {

int zoneOf(const StepZoneSettings& settings, double error_m) {
  const double e = std::abs(error_m);
  const int n = static_cast<int>(settings.zones.size());
  for (int i = 0; i < n; ++i) {
    if (e < settings.zones[static_cast<std::size_t>(i)].max_error_m) {
      return i;
    }
  }
  return n - 1;  // NaN or a last zone that is (wrongly) bounded: the largest step still applies.
}

double stepOf(const StepZoneSettings& settings, double error_m) {
  return settings.zones[static_cast<std::size_t>(zoneOf(settings, error_m))].step_m;
}

Eigen::Vector2d trackingError(const Eigen::Vector3d& p_camera_target,
                              const Eigen::Vector2d& p_camera_desired_xy) {
  return p_camera_target.head<2>() - p_camera_desired_xy;  // 000 Eq. 6
}

Eigen::Vector2d stepZoneDisplacement(const StepZoneSettings& settings,
                                     const Eigen::Vector2d& error_m) {
  const double norm = error_m.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) {
    return Eigen::Vector2d::Zero();
  }
  const double step = std::min(stepOf(settings, norm), norm);
  return error_m * (step / norm);
}

Eigen::Vector2d stepZoneVelocity(const StepZoneSettings& settings, const Eigen::Vector2d& error_m) {
  return stepZoneDisplacement(settings, error_m) / settings.cycle_s;
}

namespace {

/// Signed z step toward the wanted depth: by the zones, and below zone 0 by final_step_m until
/// the tolerance (the zones alone would stop 2 cm short).
double zStep(const StepZoneSettings& zones, const ApproachSettings& settings, double error_z) {
  const double e = std::abs(error_z);
  if (e <= settings.arrive_tolerance_m) {
    return 0.0;
  }
  double step = stepOf(zones, e);
  if (zoneOf(zones, e) == 0) {
    step = settings.final_step_m;
  }
  return std::copysign(std::min(step, e), error_z);
}

}  // namespace

ApproachCommand approachStep(const StepZoneSettings& zones, const ApproachSettings& settings,
                             const Eigen::Vector3d& p_camera_target, bool hand_stable) {
  ApproachCommand out;
  out.error_xy_m = trackingError(p_camera_target, settings.p_camera_at_grasp.head<2>());
  out.zone_xy = zoneOf(zones, out.error_xy_m.norm());
  out.v_camera.head<2>() = stepZoneVelocity(zones, out.error_xy_m);

  const double grasp_z = settings.p_camera_at_grasp.z();
  if (!hand_stable) {
    // Keep (or regain) the safety distance: retreat as well if the hand came closer.
    out.stage = ApproachStage::Tracking;
    out.error_z_m = p_camera_target.z() - (grasp_z + settings.safety_distance_m);
    out.v_camera.z() = zStep(zones, settings, out.error_z_m) / zones.cycle_s;
    return out;
  }
  out.error_z_m = p_camera_target.z() - grasp_z;
  if (out.zone_xy != 0) {
    // Stable but not yet centred: hold the depth, neither approach nor back off.
    out.stage = ApproachStage::Tracking;
    out.v_camera.z() = 0.0;
    return out;
  }
  const double dz = zStep(zones, settings, out.error_z_m);
  out.stage = dz == 0.0 ? ApproachStage::Arrived : ApproachStage::Approaching;
  out.v_camera.z() = dz / zones.cycle_s;
  return out;
}

}  // namespace handover::control
