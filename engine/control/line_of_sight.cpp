#include "engine/control/line_of_sight.h"

namespace handover::control {

void LineOfSightFilter::reset(const Eigen::Vector3d& p_world_anchor) {
  p_world_anchor_ = p_world_ = p_world_anchor;
  accepted_ = rejected_ = 0;
}

bool LineOfSightFilter::add(const Eigen::Vector3d& p_world_camera,
                            const Eigen::Vector3d& direction_world) {
  const double length = direction_world.norm();
  if (!(length > 1e-9) || !p_world_camera.allFinite() || !direction_world.allFinite()) {
    ++rejected_;
    return false;
  }
  const Eigen::Vector3d d = direction_world / length;
  const Eigen::Vector3d on_line = p_world_camera + d * d.dot(p_world_ - p_world_camera);
  const Eigen::Vector3d p = p_world_ + settings_.gain * (on_line - p_world_);
  if ((on_line - p_world_).norm() > settings_.gate_m ||
      (p - p_world_anchor_).norm() > settings_.max_shift_m) {
    ++rejected_;
    return false;
  }
  p_world_ = p;
  ++accepted_;
  return true;
}

}  // namespace handover::control
