#pragma once
// When to close the hand, and whether the grasp holds anything (003 §IV-C):
// "There are two ways to initiate a close hand command, force into the robot's hand and a
// timeout ... If the force into the palm is greater than 5N, then the arm stops moving and a
// close hand command is initiated ... To trigger the close hand command with the timeout, the
// robot hand must be stationary at the given human hand location for at least 0.5 second. If the
// hand is closed due to force or the timeout, then success is returned based on whether or not
// the fingers close all the way into a fist."

namespace handover::control {

struct CloseTriggerSettings {
  /// 003 §IV-C: force into the palm greater than 5 N.
  double palm_force_n = 5.0;
  /// 003 §IV-C: stationary for at least 0.5 s.
  double stationary_s = 0.5;
  /// "Stationary": tcp speed below this. Ours: a tremor-following hand moves ~1 cm/s.
  double stationary_speed_m_s = 0.01;
  /// "At the given human hand location": within this of the target. Ours, 004 §VI-A's 5 mm grasp
  /// threshold widened to the step-zone-0 radius of 000 §3C (2 cm), the accuracy tracking ends at.
  double at_target_m = 0.02;
};

enum class CloseReason { None, Force, Stationary };

class CloseTrigger {
 public:
  explicit CloseTrigger(const CloseTriggerSettings& settings = {}) : settings_(settings) {}

  /// One cycle. palm_force_n: external force component pushing into the palm (along the tool
  /// axis toward the flange, positive inward). Latches the first reason that fires.
  CloseReason update(double now_s, double palm_force_n, double tcp_speed_m_s,
                     double distance_to_target_m);
  void reset() {
    reason_ = CloseReason::None;
    stationary_ = false;
  }
  CloseReason reason() const { return reason_; }
  bool fired() const { return reason_ != CloseReason::None; }
  /// How long the hand has been stationary at the target (0 when not).
  double stationaryFor_s() const { return stationary_ ? last_s_ - since_s_ : 0.0; }

 private:
  CloseTriggerSettings settings_;
  CloseReason reason_ = CloseReason::None;
  bool stationary_ = false;
  double since_s_ = 0.0;
  double last_s_ = 0.0;
};

struct GraspCheckSettings {
  /// The fingers count as "all the way" closed within this of where they were sent (or of
  /// their mechanical stop). Ours: a few mm more than the finger tracking error, far less than
  /// the thinnest object worth handing over.
  double fist_margin_m = 0.004;
};

enum class GraspOutcome {
  Held,  ///< Something stopped the fingers: success (003 §IV-C).
  Fist,  ///< The fingers closed all the way: nothing held, the handoff failed (003 §IV-C).
};

/// After closing has settled: commanded_width_m is where the fingers were sent (below the
/// object's width), min_width_fist_m their fully closed stop; the closer of the two is "a fist".
GraspOutcome graspOutcome(double gripper_width_m, double commanded_width_m, double min_width_fist_m,
                          const GraspCheckSettings& settings = {});
inline bool graspHeld(double gripper_width_m, double commanded_width_m, double min_width_fist_m,
                      const GraspCheckSettings& settings = {}) {
  return graspOutcome(gripper_width_m, commanded_width_m, min_width_fist_m, settings) ==
         GraspOutcome::Held;
}

}  // namespace handover::control
