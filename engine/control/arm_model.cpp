#include "engine/control/arm_model.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "engine/control/strict_json.h"
#include "engine/resources.h"

namespace handover::control {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

/// {"translation_m": [x,y,z], "rpy_deg": [roll, pitch, yaw]}, R = Rz(yaw)·Ry(pitch)·Rx(roll).
Eigen::Isometry3d readTransform(StrictObject o) {
  const Eigen::Vector3d t = o.vector<3>("translation_m");
  const Eigen::Vector3d rpy = o.vector<3>("rpy_deg") * kDegToRad;
  o.rejectUnknown();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = t;
  return T;
}

JointModel readJoint(StrictObject o) {
  JointModel j;
  (void)o.string("name");  // for people reading the file
  j.pivot_parent_m = o.vector<3>("pivot_m");
  const Eigen::Vector3d axis = o.vector<3>("axis");
  if (axis.norm() < 1e-9) {
    o.fail("axis", "must not be zero");
  }
  j.axis = axis.normalized();
  j.lower_rad = o.number("lower_deg") * kDegToRad;
  j.upper_rad = o.number("upper_deg") * kDegToRad;
  if (!(j.lower_rad < j.upper_rad)) {
    o.fail("upper_deg", "must be above lower_deg");
  }
  j.max_speed_rad_s = o.number("max_speed_deg_s") * kDegToRad;
  if (!(j.max_speed_rad_s > 0.0)) {
    o.fail("max_speed_deg_s", "must be positive");
  }
  j.max_accel_rad_s2 = o.number("max_accel_deg_s2") * kDegToRad;
  if (!(j.max_accel_rad_s2 > 0.0)) {
    o.fail("max_accel_deg_s2", "must be positive");
  }
  if (o.has("zero_offset_deg")) {
    j.zero_offset_rad = o.number("zero_offset_deg") * kDegToRad;
  }
  o.rejectUnknown();
  return j;
}

}  // namespace

namespace {

/// One field of every joint, as a vector.
Vector6d perJoint(const std::array<JointModel, kArmJoints>& joints, double JointModel::*field) {
  Vector6d v;
  for (int i = 0; i < kArmJoints; ++i)
    v(i) = joints[static_cast<std::size_t>(i)].*field;
  return v;
}

}  // namespace

Vector6d ArmModel::lowerLimits() const {
  return perJoint(joints, &JointModel::lower_rad);
}

Vector6d ArmModel::upperLimits() const {
  return perJoint(joints, &JointModel::upper_rad);
}

Vector6d ArmModel::maxSpeeds() const {
  return perJoint(joints, &JointModel::max_speed_rad_s);
}

Vector6d ArmModel::maxAccels() const {
  return perJoint(joints, &JointModel::max_accel_rad_s2);
}

ArmModel loadArmModel(const std::filesystem::path& path) {
  const std::string file = path.string();
  StrictObject root(readJsonObject(path, "arm model"), file, "");

  ArmModel model;
  if (root.has("comment")) {
    (void)root.string("comment");  // free text for people
  }
  (void)root.string("units");
  const QJsonArray joints = root.array("joints");
  if (joints.size() != kArmJoints) {
    root.fail("joints", "must list exactly " + std::to_string(kArmJoints) + " joints");
  }
  for (int i = 0; i < kArmJoints; ++i) {
    model.joints[static_cast<std::size_t>(i)] = readJoint(root.element(joints, "joints", i));
  }
  model.T_flange_tcp = readTransform(root.object("T_flange_tcp"));
  model.T_flange_sensor = readTransform(root.object("T_flange_sensor"));
  model.T_flange_camera = readTransform(root.object("T_flange_camera"));
  model.home_q = root.vector<6>("home_q_deg") * kDegToRad;
  for (int i = 0; i < kArmJoints; ++i) {
    const JointModel& j = model.joints[static_cast<std::size_t>(i)];
    if (model.home_q(i) < j.lower_rad || model.home_q(i) > j.upper_rad) {
      root.fail("home_q_deg[" + std::to_string(i) + "]", "is outside the joint's limits");
    }
  }
  StrictObject tool = root.object("tool");
  model.tool_mass_kg = tool.number("mass_kg");
  if (model.tool_mass_kg < 0.0) {
    tool.fail("mass_kg", "must not be negative");
  }
  model.p_flange_tool_com_m = tool.vector<3>("com_flange_m");
  tool.rejectUnknown();
  root.rejectUnknown();
  return model;
}

std::filesystem::path defaultArmModelPath() {
  return resourceDir() / "robot" / "arm_model.json";
}

void forwardKinematics(const ArmModel& model, ArmData& data, const Vector6d& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    const JointModel& j = model.joints[i];
    T.translate(j.pivot_parent_m);
    data.axis_world[i] = T.linear() * j.axis;
    T.rotate(Eigen::AngleAxisd(q(static_cast<Eigen::Index>(i)) + j.zero_offset_rad, j.axis));
    data.T_world_joint[i] = T;
  }
  data.T_world_flange = T;
  data.T_world_tcp = T * model.T_flange_tcp;
  data.T_world_sensor = T * model.T_flange_sensor;
  data.T_world_camera = T * model.T_flange_camera;
}

void computeTcpJacobian(const ArmModel& model, ArmData& data, const Vector6d& q) {
  forwardKinematics(model, data, q);
  const Eigen::Vector3d p_world_tcp = data.T_world_tcp.translation();
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    const auto col = static_cast<Eigen::Index>(i);
    const Eigen::Vector3d& a = data.axis_world[i];
    // Revolute joint: the tcp moves as a point on a body spinning about the axis through the
    // joint's origin (the rotation leaves the origin where the pivot put it).
    data.J_world_tcp.block<3, 1>(0, col) =
        a.cross(p_world_tcp - data.T_world_joint[i].translation());
    data.J_world_tcp.block<3, 1>(3, col) = a;
  }
}

std::optional<Vector6d> otherWristSolution(const ArmModel& model, const Vector6d& q) {
  // Rz(θ4 + π)·Ry(−θ5)·Rz(θ6 + π) = Rz(θ4)·Ry(θ5)·Rz(θ6): the kinematic angles θ = q + zero
  // offset turn, so J5's mirror is about its offset.
  Vector6d q_other = q;
  const auto& j5 = model.joints[4];
  q_other(4) = -q(4) - 2.0 * j5.zero_offset_rad;
  for (const int i : {3, 5}) {
    const JointModel& j = model.joints[static_cast<std::size_t>(i)];
    const double centre = 0.5 * (j.lower_rad + j.upper_rad);
    const double up = q(i) + std::numbers::pi;
    const double down = q(i) - std::numbers::pi;
    q_other(i) = std::abs(up - centre) <= std::abs(down - centre) ? up : down;
  }
  for (int i = 0; i < kArmJoints; ++i) {
    const JointModel& j = model.joints[static_cast<std::size_t>(i)];
    if (q_other(i) < j.lower_rad || q_other(i) > j.upper_rad)
      return std::nullopt;
  }
  ArmData a;
  ArmData b;
  forwardKinematics(model, a, q);
  forwardKinematics(model, b, q_other);
  if ((a.T_world_flange.matrix() - b.T_world_flange.matrix()).cwiseAbs().maxCoeff() > 1e-9)
    return std::nullopt;
  return q_other;
}

}  // namespace handover::control
