#include "engine/vision/herb/hand_frame.h"

namespace handover::vision::herb {

Eigen::Isometry3d handFrame(const Eigen::Vector3d& p_world_shoulder,
                            const Eigen::Vector3d& p_world_hand,
                            const Eigen::Vector3d& fallback_z_world) {
  const Eigen::Vector3d y = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d z = p_world_hand - p_world_shoulder;
  z.z() = 0.0;
  if (z.norm() < 1e-3) {
    z = fallback_z_world;
    z.z() = 0.0;
  }
  if (z.norm() < 1e-9)
    z = -Eigen::Vector3d::UnitX();
  z.normalize();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = y.cross(z);
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = p_world_hand;
  return T;
}

}  // namespace handover::vision::herb
