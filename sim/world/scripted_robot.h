#pragma once
// A fixed robot script that drives the simulated arm from ground truth: not the engine (which
// sees only what a real robot would give it), but a way to exercise and look at the world —
// handover-sim and the benchmark run it.

#include <string_view>

#include "sim/world/sim_world.h"

namespace handover::sim {

class ScriptedRobot {
 public:
  explicit ScriptedRobot(SimWorld& world);

  /// Commands the arm for the coming step; call before SimWorld::step().
  void update();
  std::string_view stage() const;
  bool finished() const { return stage_ == Stage::Done; }

 private:
  enum class Stage {
    Approach,
    Reach,
    Close,
    WaitRelease,
    Retreat,
    AbovePick,
    Descend,
    Grip,
    Lift,
    ToHand,
    OntoPalm,
    WaitTake,
    Home,
    Done
  };
  /// Moves the tcp toward T_goal; true once there.
  bool moveTo(const Eigen::Isometry3d& T_world_goal, double max_speed_m_s);
  void enter(Stage stage);
  Eigen::Isometry3d graspOfHeldObject(double standoff_m) const;
  Eigen::Isometry3d palmDelivery(double height_m) const;
  Eigen::Isometry3d pickPose(double standoff_m, double lift_m) const;

  SimWorld& world_;
  Stage stage_;
  double stage_start_s_ = 0.0;
  Eigen::Matrix3d R_world_tool_forward_;  // tool pointing at the human (+x)
  Eigen::Isometry3d T_world_home_;
  Eigen::Vector3d tare_force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d pick_position_world_;
  int contact_steps_ = 0;
};

}  // namespace handover::sim
