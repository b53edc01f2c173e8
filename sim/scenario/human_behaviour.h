#pragma once
// The simulated human: composes the scenario's behaviour layers into one intent per step.
// Deterministic for (scenario, seed): no wall clock, no global random state.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "sim/scenario/human_intent.h"
#include "sim/scenario/human_layer.h"
#include "sim/scenario/motion.h"
#include "sim/scenario/scenario.h"

namespace handover::sim {

class HumanBehaviour {
 public:
  /// `seed` is usually scenario.seed; the benchmark varies it to get different runs.
  HumanBehaviour(const Scenario& scenario, std::uint64_t seed);
  ~HumanBehaviour();
  HumanBehaviour(HumanBehaviour&&) noexcept;
  HumanBehaviour& operator=(HumanBehaviour&&) noexcept;

  /// Call with increasing t_s; dt_s is the time since the previous call (the motion integrates
  /// over it). Returns the intent for time t_s.
  HumanIntent update(double t_s, double dt_s, const HumanSenses& senses);

  /// The last intent; before the first update, the pose at t = 0 (where the world spawns the
  /// hand: held out, closed on the object for a giver, open palm up for a receiver).
  const HumanIntent& current() const { return current_; }

 private:
  void senseGrip(double t_s, const HumanSenses& senses);

  Arm arm_;
  double shoulder_height_m_;
  Eigen::Vector3d hold_palm_;
  double grip_threshold_n_;
  std::vector<std::unique_ptr<HumanLayer>> layers_;
  PalmFollower palm_;
  RateLimited head_yaw_;
  RateLimited closure_;
  Tremor tremor_;
  std::optional<double> grip_felt_since_s_;
  HumanIntent current_;
};

}  // namespace handover::sim
