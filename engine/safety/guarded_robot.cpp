#include "engine/safety/guarded_robot.h"

#include <algorithm>
#include <cmath>

namespace handover::safety {
namespace {

bool finite(const MotionCommand& c) {
  return c.qd.allFinite() && c.twist_world.allFinite();
}

MotionCommand scaled(const MotionCommand& c, double scale) {
  MotionCommand out = c;
  out.qd *= scale;
  out.twist_world *= scale;
  return out;
}

}  // namespace

GuardedRobot::GuardedRobot(RobotLink& link, const SafetySupervisor& supervisor,
                           const GuardSettings& settings)
    : link_(link), supervisor_(supervisor), settings_(settings) {
  last_refusal_.reserve(128);  // refusals are fixed sentences below this: no allocation later
}

void GuardedRobot::observe(const RobotState& state) {
  if (std::isfinite(state.gripper_width_m)) {
    measured_width_m_ = state.gripper_width_m;
  }
}

void GuardedRobot::refuse(const char* why) {
  ++refused_;
  last_refusal_.assign(why);
}

void GuardedRobot::protectiveStop() {
  link_.protectiveStop();
  ++stops_;
  last_motion_ = MotionCommand::hold();
  stopped_ = true;
}

void GuardedRobot::send(const MotionCommand& command) {
  link_.sendMotion(command);
  last_motion_ = command;
  stopped_ = false;
}

void GuardedRobot::stop() {
  protectiveStop();
}

void GuardedRobot::move(const MotionCommand& wanted, const SafetyVerdict& verdict) {
  if (!fromSupervisor(verdict)) {
    refuse("motion refused: the verdict is not the supervisor's newest");
    protectiveStop();
    return;
  }
  if (verdict.trip != Trip::None) {
    // A hold is what a stop does anyway: only real motion counts as refused.
    if (wanted.kind != MotionCommand::Kind::Hold) {
      refuse("motion refused: safety trip latched");
    }
    protectiveStop();
    return;
  }
  if (!finite(wanted)) {
    refuse("motion refused: the command is not finite");
    protectiveStop();
    return;
  }
  const double scale =
      std::isfinite(verdict.speed_scale) ? std::clamp(verdict.speed_scale, 0.0, 1.0) : 0.0;
  if (wanted.kind == MotionCommand::Kind::Hold || scale <= 0.0) {
    send(MotionCommand::hold());
    return;
  }
  send(scaled(wanted, scale));
}

void GuardedRobot::retreat(const MotionCommand& away, const SafetyVerdict& verdict) {
  if (!fromSupervisor(verdict)) {
    refuse("retreat refused: the verdict is not the supervisor's newest");
    protectiveStop();
    return;
  }
  if (verdict.trip == Trip::None) {
    move(away, verdict);
    return;
  }
  if (!verdict.retreat_allowed) {
    refuse("retreat refused: this trip allows no retreat (link, or no direction to the human)");
    protectiveStop();
    return;
  }
  if (away.kind != MotionCommand::Kind::TcpTwist) {
    refuse("retreat refused: only a tcp twist can be judged to point away from the human");
    protectiveStop();
    return;
  }
  if (!finite(away)) {
    refuse("retreat refused: the command is not finite");
    protectiveStop();
    return;
  }
  const Eigen::Vector3d v = away.twist_world.head<3>();
  const Eigen::Vector3d w = away.twist_world.tail<3>();
  const double speed = v.norm();
  // "Away": the velocity's component toward the human is negative and the velocity lies within
  // the cone about straight away. A pure rotation is not a retreat.
  const double toward = v.dot(verdict.u_world_toward_human);
  if (speed <= 0.0 || toward > -std::cos(settings_.retreat_cone_half_angle_rad) * speed) {
    refuse("retreat refused: the velocity does not point away from the human");
    protectiveStop();
    return;
  }
  double scale = 1.0;
  if (speed > settings_.retreat_max_speed_m_s) {
    scale = std::min(scale, settings_.retreat_max_speed_m_s / speed);
  }
  const double angular = w.norm();
  if (angular > settings_.retreat_max_angular_rad_s) {
    scale = std::min(scale, settings_.retreat_max_angular_rad_s / angular);
  }
  send(scaled(away, scale));  // uniform scaling keeps the direction
  ++retreats_;
}

void GuardedRobot::relieve(const MotionCommand& along, const SafetyVerdict& verdict) {
  if (!fromSupervisor(verdict)) {
    refuse("relief refused: the verdict is not the supervisor's newest");
    protectiveStop();
    return;
  }
  if (verdict.trip == Trip::None) {
    move(along, verdict);
    return;
  }
  if (!verdict.relief_allowed) {
    refuse("relief refused: no SF_force trip with a known push and a fresh link");
    protectiveStop();
    return;
  }
  if (along.kind != MotionCommand::Kind::TcpTwist || !finite(along)) {
    refuse("relief refused: only a finite tcp twist can be judged to follow the push");
    protectiveStop();
    return;
  }
  const Eigen::Vector3d v = along.twist_world.head<3>();
  const Eigen::Vector3d& f = verdict.f_world;
  const double speed = v.norm();
  const double push = f.norm();
  // Along the push: within the cone about the measured force, and no rotation (a turning
  // gripper sweeps into whatever is near).
  if (speed <= 0.0 || !(push > 0.0) ||
      v.dot(f) < std::cos(settings_.retreat_cone_half_angle_rad) * speed * push ||
      along.twist_world.tail<3>().norm() > 0.0) {
    refuse("relief refused: the velocity does not follow the push on the tool");
    protectiveStop();
    return;
  }
  const double scale = std::min(1.0, settings_.retreat_max_speed_m_s / speed);
  send(scaled(along, scale));
  ++reliefs_;
}

void GuardedRobot::gripper(const GripperCommand& wanted, const SafetyVerdict& verdict) {
  if (!fromSupervisor(verdict)) {
    refuse("gripper refused: the verdict is not the supervisor's newest");
    return;
  }
  if (verdict.trip == Trip::LinkLost || verdict.trip == Trip::StaleState) {
    refuse("gripper refused: the robot link is not trusted");
    return;
  }
  if (!std::isfinite(wanted.width_m) || !std::isfinite(wanted.force_n)) {
    refuse("gripper refused: the command is not finite");
    return;
  }
  // The reference is what the fingers are at or were last told: a close is a target below it.
  // With neither known, every command might close.
  std::optional<double> reference;
  if (measured_width_m_) {
    reference = *measured_width_m_;
  }
  if (last_gripper_) {
    reference = reference ? std::min(*reference, last_gripper_->width_m) : last_gripper_->width_m;
  }
  const bool narrower = !reference || wanted.width_m < *reference - settings_.close_tolerance_m;
  const bool harder = last_gripper_ && wanted.width_m <= last_gripper_->width_m &&
                      wanted.force_n > last_gripper_->force_n;
  if ((narrower || harder) && verdict.forbid_close) {
    refuse("close refused: closing is forbidden (SF_hand or a safety trip)");
    return;
  }
  link_.sendGripper(wanted);
  last_gripper_ = wanted;
}

}  // namespace handover::safety
