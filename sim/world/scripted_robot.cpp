#include "sim/world/scripted_robot.h"

#include <algorithm>
#include <cmath>

namespace handover::sim {
namespace {

constexpr double kGripForceN = 20.0;
constexpr double kStageTimeoutS = 8.0;

Eigen::Isometry3d pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = p;
  return T;
}

}  // namespace

ScriptedRobot::ScriptedRobot(SimWorld& world)
    : world_(world),
      stage_(world.scenario().task == Task::FromHuman ? Stage::Approach : Stage::AbovePick),
      pick_position_world_(world.taskObject().T_world_object().translation()) {
  T_world_home_ = world_.arm().T_world_tcp();
  R_world_tool_forward_ = T_world_home_.linear();
  world_.arm().commandGripper(world_.arm().params().gripper.max_opening_m, kGripForceN);
}

std::string_view ScriptedRobot::stage() const {
  static constexpr std::string_view kNames[] = {
      "approach", "reach", "close",   "wait-release", "retreat",   "above-pick", "descend",
      "grip",     "lift",  "to-hand", "onto-palm",    "wait-take", "home",       "done"};
  return kNames[static_cast<int>(stage_)];
}

void ScriptedRobot::enter(Stage stage) {
  stage_ = stage;
  stage_start_s_ = world_.time_s();
  // Contact is a change of the wrist force: the gripper's own weight is always on the sensor.
  tare_force_ = world_.arm().trueWristWrench().head<3>();
  contact_steps_ = 0;
}

bool ScriptedRobot::moveTo(const Eigen::Isometry3d& T_world_goal, double max_speed_m_s) {
  const Eigen::Isometry3d T = world_.arm().T_world_tcp();
  Eigen::Vector3d v = 2.0 * (T_world_goal.translation() - T.translation());
  if (v.norm() > max_speed_m_s)
    v *= max_speed_m_s / v.norm();
  const Eigen::AngleAxisd err(T_world_goal.linear() * T.linear().transpose());
  Eigen::Vector3d w = 2.0 * err.angle() * err.axis();
  if (w.norm() > 1.0)
    w /= w.norm();
  Twist twist;
  twist << v, w;
  world_.arm().commandTcpTwist(twist);
  return (T_world_goal.translation() - T.translation()).norm() < 0.004 && err.angle() < 0.03;
}

Eigen::Isometry3d ScriptedRobot::graspOfHeldObject(double standoff_m) const {
  // The free upper part of the object, approached from the robot's side.
  const SimObject& object = world_.taskObject();
  const Eigen::Vector3d half = object.spec().halfExtents();
  const double grip_height = world_.arm().params().gripper.grip_height_m;
  Eigen::Vector3d p = object.T_world_object().translation();
  p.z() += std::max(0.0, half.z() - grip_height / 2 - 0.005);
  // Pads over the near part of the object, the gripper's palm just short of touching it.
  p.x() += -half.x() + grip_height / 2 - standoff_m;
  return pose(R_world_tool_forward_, p);
}

Eigen::Isometry3d ScriptedRobot::pickPose(double standoff_m, double lift_m) const {
  // From the side, tool level and turned toward the object: the arm's easy posture (a tool
  // pointing straight down at the table runs the RX90's wrist into its J5 limit).
  // Where the object stood when the pick began: a nudge must not make the target run away.
  const SimObject& object = world_.taskObject();
  const Eigen::Vector3d centre = pick_position_world_;
  const Eigen::Vector3d to_object(centre.x(), centre.y(), 0.0);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(std::atan2(to_object.y(), to_object.x()), Eigen::Vector3d::UnitZ())
          .toRotationMatrix() *
      R_world_tool_forward_;
  const double grip_height = world_.arm().params().gripper.grip_height_m;
  const Eigen::Vector3d half = object.spec().halfExtents();
  Eigen::Vector3d p = centre - to_object.normalized() * (half.x() - grip_height / 2 + standoff_m);
  p.z() += std::max(0.0, half.z() - grip_height / 2 - 0.01) + lift_m;
  return pose(R, p);
}

Eigen::Isometry3d ScriptedRobot::palmDelivery(double height_m) const {
  // Bring the object's bottom just onto the open palm.
  const Eigen::Vector3d palm = world_.human().T_world_palm().translation();
  const SimObject& object = world_.taskObject();
  const Eigen::Vector3d offset =
      world_.arm().T_world_tcp().translation() - object.T_world_object().translation();
  Eigen::Vector3d p = palm + offset;
  // 4 mm into the palm's surface (its half-thickness is 14 mm): the hand yields and feels it.
  p.z() += object.spec().halfExtents().z() + 0.010 + height_m;
  return pose(R_world_tool_forward_, p);
}

void ScriptedRobot::update() {
  SimArm& arm = world_.arm();
  const double in_stage = world_.time_s() - stage_start_s_;
  const double open = arm.params().gripper.max_opening_m;
  const bool timed_out = in_stage > kStageTimeoutS;
  switch (stage_) {
    case Stage::Approach:
      if (moveTo(graspOfHeldObject(0.25), 0.3) || timed_out)
        enter(Stage::Reach);
      break;
    case Stage::Reach:
      // The hand yields a little when touched, so contact also ends the reach.
      // Contact: the wrist force changed by 4 N for 20 ms (shorter spikes are the arm's own
      // acceleration).
      contact_steps_ =
          (arm.trueWristWrench().head<3>() - tare_force_).norm() > 4.0 ? contact_steps_ + 1 : 0;
      if (moveTo(graspOfHeldObject(0.0), 0.12) || contact_steps_ > 20 || timed_out) {
        enter(Stage::Close);
      }
      break;
    case Stage::Close:
      arm.protectiveStop();
      arm.commandGripper(0.0, kGripForceN);
      if (in_stage > 0.6)
        enter(Stage::WaitRelease);
      break;
    case Stage::WaitRelease:
      arm.protectiveStop();
      if (world_.human().held() == nullptr || timed_out)
        enter(Stage::Retreat);
      break;
    case Stage::Retreat:
      if (moveTo(T_world_home_, 0.3) || timed_out)
        enter(Stage::Done);
      break;
    case Stage::AbovePick:
      if (moveTo(pickPose(0.20, 0.0), 0.3) || timed_out)
        enter(Stage::Descend);
      break;
    case Stage::Descend:
      if (moveTo(pickPose(0.0, 0.0), 0.1) || timed_out)
        enter(Stage::Grip);
      break;
    case Stage::Grip:
      arm.protectiveStop();
      arm.commandGripper(0.0, kGripForceN);
      if (in_stage > 0.6)
        enter(Stage::Lift);
      break;
    case Stage::Lift:
      if (moveTo(pickPose(0.0, 0.15), 0.2) || timed_out)
        enter(Stage::ToHand);
      break;
    case Stage::ToHand:
      if (moveTo(palmDelivery(0.10), 0.3) || timed_out)
        enter(Stage::OntoPalm);
      break;
    case Stage::OntoPalm:
      if (moveTo(palmDelivery(0.0), 0.08) || world_.human().closure() > 0.5 || timed_out) {
        enter(Stage::WaitTake);
      }
      break;
    case Stage::WaitTake:
      arm.protectiveStop();
      if (world_.human().held() == &world_.taskObject())
        arm.commandGripper(open, kGripForceN);
      if ((world_.human().held() != nullptr && in_stage > 1.0) || timed_out)
        enter(Stage::Home);
      break;
    case Stage::Home:
      arm.commandGripper(open, kGripForceN);
      if (moveTo(T_world_home_, 0.3) || timed_out)
        enter(Stage::Done);
      break;
    case Stage::Done:
      arm.protectiveStop();
      break;
  }
}

}  // namespace handover::sim
