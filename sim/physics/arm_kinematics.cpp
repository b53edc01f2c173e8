#include "sim/physics/arm_kinematics.h"

#include <algorithm>

namespace handover::sim {

ArmKinematics::ArmKinematics(const ArmParams& params) : joints_(params.joints) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  pivots_ = {Eigen::Vector3d::Zero(),
             params.shoulder_height_m * z,
             params.upper_arm_m * z,
             params.forearm_roll_offset_m * z,
             (params.forearm_m - params.forearm_roll_offset_m) * z,
             params.wrist_to_flange_m * z};
  axes_ = {z, y, y, z, y, z};

  T_flange_tcp_ = Eigen::Isometry3d::Identity();
  T_flange_tcp_.translation() = params.tcpOffsetM() * z;
  T_flange_sensor_ = Eigen::Isometry3d::Identity();
  T_flange_sensor_.translation() = params.ft.thickness_m * z;

  T_flange_camera_ = Eigen::Isometry3d::Identity();
  // Columns: camera x = -flange y, camera y = flange x, camera z = flange z.
  T_flange_camera_.linear() << 0.0, 1.0, 0.0,  //
      -1.0, 0.0, 0.0,                          //
      0.0, 0.0, 1.0;
  T_flange_camera_.translation() = Eigen::Vector3d(-params.camera.offset_from_tool_axis_m, 0.0,
                                                   params.camera.offset_along_tool_m);
}

std::array<Eigen::Isometry3d, 6> ArmKinematics::jointFrames(const Vector6d& q) const {
  std::array<Eigen::Isometry3d, 6> frames;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < 6; ++i) {
    T.translate(pivots_[i]);
    T.rotate(Eigen::AngleAxisd(q(static_cast<Eigen::Index>(i)), axes_[i]));
    frames[i] = T;
  }
  return frames;
}

Eigen::Isometry3d ArmKinematics::T_base_flange(const Vector6d& q) const {
  return jointFrames(q)[5];
}

Eigen::Isometry3d ArmKinematics::T_base_tcp(const Vector6d& q) const {
  return T_base_flange(q) * T_flange_tcp_;
}

Matrix6d ArmKinematics::jacobianTcp(const Vector6d& q) const {
  const auto frames = jointFrames(q);
  const Eigen::Vector3d p_tcp = (frames[5] * T_flange_tcp_).translation();
  Matrix6d J;
  for (std::size_t i = 0; i < 6; ++i) {
    const Eigen::Vector3d a = frames[i].linear() * axes_[i];
    const auto col = static_cast<Eigen::Index>(i);
    J.block<3, 1>(0, col) = a.cross(p_tcp - frames[i].translation());
    J.block<3, 1>(3, col) = a;
  }
  return J;
}

Vector6d ArmKinematics::clampToLimits(const Vector6d& q) const {
  Vector6d out = q;
  for (std::size_t i = 0; i < 6; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    out(k) = std::clamp(q(k), joints_[i].lower_rad, joints_[i].upper_rad);
  }
  return out;
}

bool ArmKinematics::solveTcpPose(const Eigen::Isometry3d& T_base_tcp_target, Vector6d& q,
                                 int max_iterations) const {
  constexpr double kDamping = 1e-3;
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::Isometry3d T = T_base_tcp(q);
    Vector6d err;
    err.head<3>() = T_base_tcp_target.translation() - T.translation();
    const Eigen::AngleAxisd rot(T_base_tcp_target.linear() * T.linear().transpose());
    err.tail<3>() = rot.angle() * rot.axis();
    if (err.head<3>().norm() < 1e-9 && err.tail<3>().norm() < 1e-9) {
      return true;
    }
    const Matrix6d J = jacobianTcp(q);
    const Matrix6d JJt = J * J.transpose() + kDamping * kDamping * Matrix6d::Identity();
    q = clampToLimits(q + J.transpose() * JJt.ldlt().solve(err));
  }
  return false;
}

}  // namespace handover::sim
