#include "sim/link/sim_robot_link.h"

#include <QString>

namespace handover::sim {

SimRobotLink::SimRobotLink(SimWorld& world, const SimLinkOptions& options)
    : world_(world), options_(options) {
  if (options_.skeleton) {
    SimSkeletonParams params;
    params.seed = world.seed() ^ 0x5ce1e7011ULL;
    skeleton_.emplace(world_, params);
  }
}

bool SimRobotLink::dropped() const {
  const auto& at = world_.scenario().link_drop_at_s;
  return at && world_.time_s() >= *at;
}

void SimRobotLink::step() {
  SimArm& arm = world_.arm();
  if (dropped() &&
      world_.time_s() >= *world_.scenario().link_drop_at_s + options_.controller_watchdog_s) {
    // No command for longer than its watchdog: the controller stops the arm by itself.
    arm.protectiveStop();
  } else if (stopped_) {
    arm.protectiveStop();
  } else {
    switch (motion_.kind) {
      case MotionCommand::Kind::Hold:
        arm.protectiveStop();
        break;
      case MotionCommand::Kind::JointVelocity:
        arm.commandJointVelocities(motion_.qd);
        break;
      case MotionCommand::Kind::TcpTwist:
        arm.commandTcpTwist(motion_.twist_world);
        break;
    }
  }
  world_.step();
  if (world_.cameraFrameDue())
    expose();
  if (in_flight_ready_s_ && world_.time_s() >= *in_flight_ready_s_ - 1e-9) {
    std::swap(in_flight_, delivered_);
    in_flight_ready_s_.reset();
    fresh_frame_ = true;
  }
}

void SimRobotLink::expose() {
  // The camera pose the controller reports with the frame: its kinematics at exposure (the
  // simulated controller's kinematics are the true ones; the engine's model is not).
  if (options_.render_frames) {
    world_.renderEyeInHand(in_flight_);
  } else {
    in_flight_.intrinsics = kinectIntrinsics();
    in_flight_.T_world_camera = world_.arm().T_world_camera();
    in_flight_.bgr.release();
    in_flight_.depth_m.release();
  }
  in_flight_.stamp_s = world_.time_s();
  in_flight_ready_s_ = world_.time_s() + options_.frame_latency_s;
}

bool SimRobotLink::readState(RobotState& state) {
  if (dropped())
    return false;
  const SimArm& arm = world_.arm();
  state.stamp_s = world_.time_s();
  state.q = arm.q();
  state.qd = arm.qd();
  state.T_world_tcp = arm.T_world_tcp();
  state.wrench_sensor = arm.wristWrench();
  state.gripper_width_m = arm.gripperWidth();
  state.gripper_force_n = arm.gripperForce();
  state.faults = kFaultNone;
  const Wrench& w = state.wrench_sensor;
  if (w.head<3>().cwiseAbs().maxCoeff() >= arm.params().ft.force_range_n ||
      w.tail<3>().cwiseAbs().maxCoeff() >= arm.params().ft.torque_range_nm)
    state.faults |= kFaultSensorSaturated;
  if (stopped_)
    state.faults |= kFaultProtectiveStop;
  return true;
}

bool SimRobotLink::readFrame(CameraFrame& frame) {
  if (dropped() || !fresh_frame_)
    return false;
  fresh_frame_ = false;
  frame.stamp_s = delivered_.stamp_s;
  frame.intrinsics = delivered_.intrinsics;
  frame.T_world_camera = delivered_.T_world_camera;
  // copyTo reuses the caller's buffers once they have the size.
  if (delivered_.bgr.empty())
    frame.bgr.release();
  else
    delivered_.bgr.copyTo(frame.bgr);
  if (delivered_.depth_m.empty())
    frame.depth_m.release();
  else
    delivered_.depth_m.copyTo(frame.depth_m);
  return true;
}

std::optional<Eigen::Isometry3d> SimRobotLink::trueCameraPose(double stamp_s) const {
  if (delivered_.stamp_s != stamp_s)
    return std::nullopt;
  return delivered_.T_world_camera;
}

std::optional<Skeleton> SimRobotLink::readSkeleton() {
  if (dropped() || !skeleton_)
    return std::nullopt;
  return skeleton_->latest(world_.time_s());
}

void SimRobotLink::sendMotion(const MotionCommand& command) {
  if (dropped())
    return;
  motion_ = command;
  stopped_ = false;
}

void SimRobotLink::sendGripper(const GripperCommand& command) {
  if (dropped())
    return;
  world_.arm().commandGripper(command.width_m, command.force_n);
}

void SimRobotLink::protectiveStop() {
  if (dropped())
    return;
  stopped_ = true;
  motion_ = MotionCommand::hold();
}

std::string SimRobotLink::describe() const {
  return QStringLiteral("simulation %1 seed %2")
      .arg(QString::fromStdString(world_.scenario().name))
      .arg(world_.seed())
      .toStdString();
}

}  // namespace handover::sim
