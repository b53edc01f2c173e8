#include "engine/control/close_trigger.h"

#include <algorithm>

namespace handover::control {

CloseReason CloseTrigger::update(double now_s, double palm_force_n, double tcp_speed_m_s,
                                 double distance_to_target_m) {
  if (reason_ != CloseReason::None) {
    return reason_;
  }
  if (palm_force_n > settings_.palm_force_n) {  // 003 §IV-C: > 5 N into the palm
    reason_ = CloseReason::Force;
    return reason_;
  }
  const bool still_here = tcp_speed_m_s < settings_.stationary_speed_m_s &&
                          distance_to_target_m < settings_.at_target_m;
  if (!still_here || now_s < last_s_) {
    stationary_ = false;
  }
  if (still_here && !stationary_) {
    stationary_ = true;
    since_s_ = now_s;
  }
  last_s_ = now_s;
  if (stationary_ && now_s - since_s_ >= settings_.stationary_s) {  // 003 §IV-C: 0.5 s
    reason_ = CloseReason::Stationary;
  }
  return reason_;
}

GraspOutcome graspOutcome(double gripper_width_m, double commanded_width_m, double min_width_fist_m,
                          const GraspCheckSettings& settings) {
  const double closed_m = std::max(commanded_width_m, min_width_fist_m);
  return gripper_width_m <= closed_m + settings.fist_margin_m ? GraspOutcome::Fist
                                                              : GraspOutcome::Held;
}

}  // namespace handover::control
