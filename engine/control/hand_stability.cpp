#include "engine/control/hand_stability.h"

namespace handover::control {

bool HandStability::update(double now_s, const Eigen::Vector3d& p_world_target) {
  const bool restart = !has_anchor_ || !p_world_target.allFinite() || now_s < last_s_ ||
                       now_s - last_s_ > settings_.max_gap_s ||
                       (p_world_target - p_world_anchor_).norm() > settings_.radius_m;
  if (!p_world_target.allFinite()) {
    has_anchor_ = false;  // an unusable observation says nothing about stillness
    return false;
  }
  if (restart) {
    has_anchor_ = true;
    p_world_anchor_ = p_world_target;
    since_s_ = now_s;
  }
  last_s_ = now_s;
  return stable();
}

}  // namespace handover::control
