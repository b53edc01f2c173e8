#pragma once
// Layers that decide what the hand does with the object: the giver's release policy and the
// receiver's close-and-pull (000 §3E: the human only opens or closes the hand).

#include <optional>

#include "sim/scenario/behaviour_params.h"
#include "sim/scenario/human_layer.h"

namespace handover::sim {

/// Holds the object (fingers closed around it) and lets go `delay_s` after the robot's grip is
/// felt — unless another layer asks it to hold on, or the policy is never.
class GiveLayer final : public HumanLayer {
 public:
  GiveLayer(const GiveParams& p, Arm arm);
  void update(HumanStep& step) override;

 private:
  GiveParams p_;
  Arm arm_;
  Eigen::Vector3d rest_;
  std::optional<double> released_s_;
};

/// Open palm up; closes `reaction_s` after the object touches it, then pulls toward the body
/// with a force ramp; once the robot lets go, takes the object in.
class ReceiveLayer final : public HumanLayer {
 public:
  explicit ReceiveLayer(const ReceiveParams& p) : p_(p) {}
  void update(HumanStep& step) override;

 private:
  ReceiveParams p_;
  std::optional<double> contact_s_;
  std::optional<double> taken_s_;
};

}  // namespace handover::sim
