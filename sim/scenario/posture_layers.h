#pragma once
// Layers that decide where the hand (and body, head) goes: hold out, wander, jump, distracted,
// hidden, lean in, hold-and-drive. Each is driven by its own parameter block.

#include <optional>

#include "sim/scenario/behaviour_params.h"
#include "sim/scenario/human_layer.h"
#include "sim/scenario/motion.h"

namespace handover::sim {

/// Always first: the hand held out at the hold-out point.
class HoldOutLayer final : public HumanLayer {
 public:
  explicit HoldOutLayer(const HoldOutParams& p) : p_(p) {}
  void update(HumanStep& step) override;

 private:
  HoldOutParams p_;
};

class WanderLayer final : public HumanLayer {
 public:
  WanderLayer(const WanderParams& p, Rng rng) : p_(p), rng_(rng) {}
  void update(HumanStep& step) override;

 private:
  WanderParams p_;
  Rng rng_;
  double next_goal_s_ = 0.0;
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();
  bool wrong_way_ = false;
};

class JumpLayer final : public HumanLayer {
 public:
  explicit JumpLayer(const JumpParams& p) : p_(p) {}
  void update(HumanStep& step) override;

 private:
  JumpParams p_;
};

class DistractedLayer final : public HumanLayer {
 public:
  explicit DistractedLayer(const DistractedParams& p) : p_(p) {}
  void update(HumanStep& step) override;

 private:
  DistractedParams p_;
};

/// Behind the back and back again, by way of a point beside the body so the hand never passes
/// through the torso.
class HiddenLayer final : public HumanLayer {
 public:
  HiddenLayer(const HiddenParams& p, Arm arm);
  void update(HumanStep& step) override;

 private:
  enum class Phase { Out, GoingSide, Behind, ReturningSide };
  HiddenParams p_;
  Eigen::Vector3d side_;
  Eigen::Vector3d behind_;
  Phase phase_ = Phase::Out;
  std::optional<double> looked_at_s_;  ///< When the robot's camera first faced the hand.
};

class LeanLayer final : public HumanLayer {
 public:
  explicit LeanLayer(const LeanParams& p) : p_(p) {}
  void update(HumanStep& step) override;

 private:
  LeanParams p_;
};

/// Keeps holding after the robot's grip and moves along the path; asks the giver to hold on
/// until the path ends.
class DriveLayer final : public HumanLayer {
 public:
  explicit DriveLayer(const DriveParams& p) : p_(p) {}
  void update(HumanStep& step) override;

 private:
  Eigen::Vector3d offsetAt(double tau_s) const;
  DriveParams p_;
  std::optional<double> start_s_;
};

/// Minimum-jerk blend 0 → 1 over s ∈ [0, 1] (zero velocity and acceleration at both ends).
double minimumJerk(double s);

}  // namespace handover::sim
