#pragma once
// Small geometric helpers the phases share: tool orientations and pose errors.

#include <Eigen/Geometry>
#include <algorithm>

#include "engine/control/arm_model.h"
#include "engine/control/gripper_model.h"
#include "engine/control/guarded_descent.h"

namespace handover::task {

/// Where a held box lies relative to the tcp: the grip is on its upper band near its face, so
/// its centre is `ahead_m` further along the tool axis and its bottom `below_m` under the tcp.
struct HeldObjectOffsets {
  double ahead_m;
  double below_m;
};
inline HeldObjectOffsets heldObjectOffsets(const control::GripperModel& gripper,
                                           const Eigen::Vector3d& size_m) {
  return {std::max(0.0, 0.5 * size_m.x() - gripper.grasp_depth_m),
          std::max(0.02, size_m.z() - gripper.grip_below_top_m)};
}

inline Eigen::Isometry3d makePose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = p;
  return T;
}

/// The home orientation turned about world z by `yaw_rad` and pitched down by `pitch_rad`.
inline Eigen::Matrix3d turnedTool(const Eigen::Matrix3d& R_world_home, double yaw_rad,
                                  double pitch_rad = 0.0) {
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()))
             .toRotationMatrix() *
         R_world_home;
}

/// `R_world_tool` pitched down by `pitch_rad` about the horizontal axis across its tool axis
/// (z): the tool axis tips toward the floor, the closing axis stays where it was.
inline Eigen::Matrix3d pitchedDown(const Eigen::Matrix3d& R_world_tool, double pitch_rad) {
  if (pitch_rad == 0.0)
    return R_world_tool;
  const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(R_world_tool.col(2));
  if (across.norm() < 1e-9)
    return R_world_tool;
  return Eigen::AngleAxisd(pitch_rad, across.normalized()).toRotationMatrix() * R_world_tool;
}

/// The tool moved back along its own axis by `back_m` and up by `up_m`, orientation kept.
inline Eigen::Isometry3d backAndUp(Eigen::Isometry3d T_world_tcp, double back_m, double up_m) {
  T_world_tcp.translation() -= T_world_tcp.linear().col(2) * back_m;
  T_world_tcp.translation().z() += up_m;
  return T_world_tcp;
}

inline double positionError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

inline bool reached(const Eigen::Isometry3d& T, const Eigen::Isometry3d& goal, double tol_m,
                    double tol_rad = 0.05) {
  return control::withinTolerance(T, goal, tol_m, tol_rad);
}

/// The target's position in the current camera frame, through the engine's model.
inline Eigen::Vector3d inCamera(const control::ArmData& arm, const Eigen::Vector3d& p_world) {
  return arm.T_world_camera.inverse() * p_world;
}

}  // namespace handover::task
