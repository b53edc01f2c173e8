#pragma once
// "The human hand doesn't move anymore" (000 §3C): the target's world position stayed inside a
// small sphere for a while. The sphere is anchored where the still period began, so a slow
// drift ends it as surely as a jump; a hand tremor (about 1.5 mm at 8–12 Hz) stays inside it.

#include <Eigen/Core>

namespace handover::control {

struct HandStabilitySettings {
  /// Radius the target must stay within. Ours: ten times a hand's tremor, half the zone-0 error
  /// of 000 §3C (2 cm), so a "stable" hand can still be tracked into zone 0.
  double radius_m = 0.02;
  /// How long it must stay there. Ours, as 003 §IV-C's 0.5 s stationary trigger.
  double duration_s = 0.5;
  /// No sample for longer than this (hand hidden, frames dropped) starts the count again.
  double max_gap_s = 0.5;
};

class HandStability {
 public:
  explicit HandStability(const HandStabilitySettings& settings = {}) : settings_(settings) {}

  /// Feeds one observation; returns stable(). A jump out of the sphere, a gap or time running
  /// backwards restarts the still period at this sample.
  bool update(double now_s, const Eigen::Vector3d& p_world_target);
  /// Forgets the history (target lost, a new episode).
  void reset() { has_anchor_ = false; }

  bool stable() const { return has_anchor_ && stillFor_s() >= settings_.duration_s; }
  /// Length of the current still period (0 without samples).
  double stillFor_s() const { return has_anchor_ ? last_s_ - since_s_ : 0.0; }
  /// Where the still period began.
  const Eigen::Vector3d& anchor() const { return p_world_anchor_; }
  const HandStabilitySettings& settings() const { return settings_; }

 private:
  HandStabilitySettings settings_;
  bool has_anchor_ = false;
  Eigen::Vector3d p_world_anchor_ = Eigen::Vector3d::Zero();
  double since_s_ = 0.0;
  double last_s_ = 0.0;
};

}  // namespace handover::control
