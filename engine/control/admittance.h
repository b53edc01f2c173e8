#pragma once
// Compliance while robot and human both hold the object (000 §3E: "the robot will comply with
// the motion of the human hand based on user of the force sensor"), the zero-force loop that has
// priority over the visual loop (004 §VI-B), and the release when the human pulls (000 §3E).

#include <Eigen/Core>

namespace handover::control {

/// Virtual mass–damper per world axis: M·v̇ + D·v = f (f after the dead band). 000 and 004 give
/// no numbers; ours make the time constant M/D = 50 ms (faster than a hand's motion, slower
/// than the 30 Hz cycle) and a 10 N push yield 0.2 m/s.
struct AdmittanceSettings {
  Eigen::Vector3d mass_kg{2.0, 2.0, 2.0};
  Eigen::Vector3d damping_ns_m{50.0, 50.0, 50.0};
  /// Forces below this (norm) are ignored and larger ones reduced by it, so the output is
  /// continuous. Ours: above the reading a moving hand's inertia leaves after the tool's
  /// gravity is removed (003 §IV-C notes it for the 5 N trigger), below that trigger.
  double dead_band_n = 1.5;
  /// Speed limit on the output (norm); the state is clamped too, so it does not wind up.
  double max_speed_m_s = 0.15;
};

class Admittance {
 public:
  explicit Admittance(const AdmittanceSettings& settings = {}) : settings_(settings) {}

  /// Integrates one cycle with the force held over dt (exact discretisation of the first-order
  /// system, so the response does not depend on the cycle rate). Returns the tcp velocity.
  const Eigen::Vector3d& update(const Eigen::Vector3d& f_ext_world, double dt_s);
  void reset(const Eigen::Vector3d& v_world = Eigen::Vector3d::Zero()) { v_world_ = v_world; }

  const Eigen::Vector3d& velocity() const { return v_world_; }
  const AdmittanceSettings& settings() const { return settings_; }
  /// The force after the dead band.
  Eigen::Vector3d deadBanded(const Eigen::Vector3d& f) const;

 private:
  AdmittanceSettings settings_;
  Eigen::Vector3d v_world_ = Eigen::Vector3d::Zero();
};

/// 004 §VI-B: "combining the visual servoing control and a zero force control loop, which has a
/// higher priority ... obstacles (e.g. top of a table) will suspend the visual controlled
/// servoing loop, when they are hit with the hand."
struct ZeroForcePrioritySettings {
  /// 004's "contact threshold" has no number; ours is 003 §IV-C's 5 N, the smallest force the
  /// moving hand's own inertia does not fake.
  double contact_threshold_n = 5.0;
  /// The visual loop resumes only when the force has fallen below this (hysteresis).
  double resume_threshold_n = 3.0;
  /// A contact is the threshold exceeded this long. Ours: starting a fast move, the tool's own
  /// inertia reads 7–8 N on the wrist sensor for ~10 ms (`raise`, measured in hold-and-drive).
  double contact_hold_s = 0.03;
};

class ZeroForcePriority {
 public:
  explicit ZeroForcePriority(const ZeroForcePrioritySettings& settings = {})
      : settings_(settings) {}

  /// Without contact the visual command alone (below the threshold the wrist reads the tool's
  /// own inertia and the sensor's noise, not an obstacle: adding their yield only perturbed
  /// every free motion); with contact the visual command is suspended and only the zero-force
  /// loop drives.
  Eigen::Vector3d combine(const Eigen::Vector3d& v_visual_world,
                          const Eigen::Vector3d& v_zero_force_world,
                          const Eigen::Vector3d& f_ext_world, double dt_s);
  bool visualSuspended() const { return suspended_; }
  void reset() {
    suspended_ = false;
    above_s_ = 0.0;
  }

 private:
  ZeroForcePrioritySettings settings_;
  bool suspended_ = false;
  double above_s_ = 0.0;  ///< How long the force has been above the contact threshold.
};

/// 000 §3E: to the human, the robot "will release the object when the human pulls the object with
/// desired force". The pull is the external force along pull_direction_world (robot → human).
struct PullReleaseSettings {
  /// 000's "desired force" has no number; ours is 003 §IV-C's 5 N into-the-palm trigger, the
  /// same deliberate push/pull a person makes without being told.
  double pull_force_n = 5.0;
  /// Held this long, so a jolt while walking the object does not drop it. Ours.
  double hold_s = 0.1;
  /// Human stands on the world +x side facing −x (scene_layout).
  Eigen::Vector3d pull_direction_world{1.0, 0.0, 0.0};
};

class PullRelease {
 public:
  explicit PullRelease(const PullReleaseSettings& settings = {}) : settings_(settings) {}

  /// True (latched) once the pull has exceeded the force for hold_s.
  bool update(double now_s, const Eigen::Vector3d& f_ext_world);
  void reset() {
    released_ = false;
    pulling_ = false;
  }
  bool released() const { return released_; }
  /// The latest pull force along the direction.
  double pull_n() const { return pull_n_; }

 private:
  PullReleaseSettings settings_;
  bool released_ = false;
  bool pulling_ = false;
  double since_s_ = 0.0;
  double pull_n_ = 0.0;
};

}  // namespace handover::control
