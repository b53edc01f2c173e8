#pragma once
// A behaviour is a layer: each update the layers run in a fixed order over one shared step,
// and each overrides only what it is about (where the hand goes, whether it grips, ...). A
// scenario's parameters pick the layers, so behaviours compose without knowing each other.

#include <Eigen/Core>
#include <optional>

#include "sim/scenario/human_geometry.h"
#include "sim/scenario/human_intent.h"

namespace handover::sim {

struct HumanStep {
  double t_s = 0.0;
  double dt_s = 0.0;
  const HumanSenses* senses = nullptr;
  Arm arm = Arm::Right;
  double shoulder_height_m = human::kShoulderHeight_m;
  Eigen::Vector3d hold_palm_human = Eigen::Vector3d::Zero();  ///< The hold-out point.
  Eigen::Vector3d palm_now_human = Eigen::Vector3d::Zero();   ///< Smoothed target so far.
  /// Since when the giver feels the robot's grip (with hysteresis); empty while not felt.
  std::optional<double> robot_grip_felt_since_s;

  // Written by layers:
  Eigen::Vector3d palm_goal_human = Eigen::Vector3d::Zero();
  double max_speed_mps = 0.5;
  double closure_goal = 0.0;
  double head_yaw_goal_rad = 0.0;
  bool hold_requested = false;  ///< Some layer needs the giver to keep holding for now.
  HumanIntent intent;           ///< grip, pull force, lean, fingers, orientation, activity.
};

class HumanLayer {
 public:
  virtual ~HumanLayer() = default;
  virtual void update(HumanStep& step) = 0;
};

}  // namespace handover::sim
