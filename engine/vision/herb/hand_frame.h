#pragma once
// HERB's hand frame h (003 §II, Fig. 2): origin at the hand; Z lies in the world X-Y plane and
// points along the shoulder→hand direction; Y points up, opposing gravity; X = Y × Z.

#include <Eigen/Geometry>

namespace handover::vision::herb {

/// T_world_hand for a hand and its shoulder (world, z up). When the hand is straight above or
/// below the shoulder (no horizontal direction), Z falls back to `fallback_z_world` flattened.
Eigen::Isometry3d handFrame(const Eigen::Vector3d& p_world_shoulder,
                            const Eigen::Vector3d& p_world_hand,
                            const Eigen::Vector3d& fallback_z_world = -Eigen::Vector3d::UnitX());

}  // namespace handover::vision::herb
