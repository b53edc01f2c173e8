#pragma once
// The pointing gesture of 002 (§2.2, Fig. 1–3): the human points with the index finger at the
// object it wants, before it holds out the open hand to receive it. The hand is held beside the
// object, thumb up, finger and object in one vertical plane (002 §3.3 assumes φ = 0: finger and
// object on one plane, equidistant from the camera).

#include "sim/scenario/behaviour_params.h"
#include "sim/scenario/human_layer.h"
#include "sim/scenario/motion.h"

namespace handover::sim {

namespace human {
/// Tip of the straight index finger in the palm frame, as human_drawing.cpp draws it: knuckle
/// 4.5 cm ahead of the palm centre, on the thumb's side, 0.85 × (4.5 + 3.5) cm long.
Eigen::Vector3d indexTipInPalm(Arm arm);
}  // namespace human

/// Runs last: while pointing it decides the whole hand (where, how turned, fingers).
class PointLayer final : public HumanLayer {
 public:
  /// `object_id`: the catalogue id resolved from the params (or the scenario's object);
  /// `rng` draws the gesture's own aiming error once.
  PointLayer(const PointParams& p, int object_id, Rng rng);
  void update(HumanStep& step) override;

  double aimErrorRad() const { return aim_error_rad_; }

 private:
  PointParams p_;
  int object_id_;
  double aim_error_rad_;
};

}  // namespace handover::sim
