#include "engine/control/tap_detector.h"

#include <cmath>
#include <numbers>

namespace handover::control {

bool TapDetector::update(double now_s, const Eigen::Vector3d& f_ext_world) {
  return updateShear(now_s, f_ext_world.dot(settings_.shear_direction_world.normalized()));
}

bool TapDetector::updateShear(double now_s, double shear_n) {
  if (!std::isfinite(shear_n)) {
    return fired_;
  }
  if (!started_) {
    started_ = true;
    armed_s_ = now_s;
    last_s_ = now_s;
    shear_stage1_n_ = shear_n;
    shear_filtered_n_ = shear_n;
    derivative_n_s_ = 0.0;
    peak_n_s_ = 0.0;
    return fired_;
  }
  const double dt = now_s - last_s_;
  if (!(dt > 0.0)) {
    return fired_;  // a repeated or out-of-order sample carries no derivative
  }
  last_s_ = now_s;
  const double alpha = 1.0 - std::exp(-2.0 * std::numbers::pi * settings_.cutoff_hz * dt);
  const double previous = shear_filtered_n_;
  shear_stage1_n_ += alpha * (shear_n - shear_stage1_n_);
  shear_filtered_n_ += alpha * (shear_stage1_n_ - shear_filtered_n_);
  derivative_n_s_ = (shear_filtered_n_ - previous) / dt;
  if (now_s - armed_s_ < settings_.settle_s) {
    return fired_;
  }
  if (derivative_n_s_ > peak_n_s_) {
    peak_n_s_ = derivative_n_s_;
  }
  // 002: release when the time derivative of the shearing force exceeds the threshold.
  if (derivative_n_s_ > settings_.derivative_threshold_n_s) {
    fired_ = true;
  }
  return fired_;
}

}  // namespace handover::control
