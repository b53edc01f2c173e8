#include "engine/control/admittance.h"

#include <cmath>

namespace handover::control {

Eigen::Vector3d Admittance::deadBanded(const Eigen::Vector3d& f) const {
  const double norm = f.norm();
  if (!(norm > settings_.dead_band_n) || !std::isfinite(norm)) {
    return Eigen::Vector3d::Zero();
  }
  return f * ((norm - settings_.dead_band_n) / norm);
}

const Eigen::Vector3d& Admittance::update(const Eigen::Vector3d& f_ext_world, double dt_s) {
  if (!(dt_s > 0.0)) {
    return v_world_;
  }
  const Eigen::Vector3d f = deadBanded(f_ext_world);
  for (int i = 0; i < 3; ++i) {
    const double m = settings_.mass_kg(i);
    const double d = settings_.damping_ns_m(i);
    // M v̇ + D v = f with f constant over dt: v(t+dt) = v∞ + (v − v∞)·e^{−dt·D/M}, v∞ = f/D.
    const double decay = std::exp(-dt_s * d / m);
    const double v_inf = f(i) / d;
    v_world_(i) = v_inf + (v_world_(i) - v_inf) * decay;
  }
  const double speed = v_world_.norm();
  if (speed > settings_.max_speed_m_s) {
    v_world_ *= settings_.max_speed_m_s / speed;
  }
  return v_world_;
}

Eigen::Vector3d ZeroForcePriority::combine(const Eigen::Vector3d& v_visual_world,
                                           const Eigen::Vector3d& v_zero_force_world,
                                           const Eigen::Vector3d& f_ext_world, double dt_s) {
  const double f = f_ext_world.norm();
  if (suspended_) {
    suspended_ = !(f < settings_.resume_threshold_n);  // NaN force keeps the visual loop off
  } else if (!std::isfinite(f)) {
    suspended_ = true;
  } else {
    above_s_ = f > settings_.contact_threshold_n ? above_s_ + dt_s : 0.0;
    suspended_ = above_s_ >= settings_.contact_hold_s;
  }
  if (suspended_)
    above_s_ = 0.0;
  return suspended_ ? v_zero_force_world : v_visual_world;
}

bool PullRelease::update(double now_s, const Eigen::Vector3d& f_ext_world) {
  pull_n_ = f_ext_world.dot(settings_.pull_direction_world.normalized());
  if (released_) {
    return true;
  }
  if (pull_n_ > settings_.pull_force_n) {
    if (!pulling_) {
      pulling_ = true;
      since_s_ = now_s;
    }
    released_ = now_s - since_s_ >= settings_.hold_s;
  } else {
    pulling_ = false;
  }
  return released_;
}

}  // namespace handover::control
