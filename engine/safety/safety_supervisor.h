#pragma once
// The safety supervisor: every control cycle it judges the three safety features of 000 §3D
// (SF_body, SF_hand, SF_force), the vision loss of 004 §VI-A and the link and frame watchdogs,
// and says how fast the robot may go. A trip is latched until reset(): the robot stops (the
// GuardedRobot sees to it), the engine cancels or retreats.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/safety/safety_inputs.h"
#include "engine/safety/safety_settings.h"
#include "engine/safety/trip.h"

namespace handover::safety {

struct SafetyVerdict {
  Trip trip = Trip::None;
  /// Why: on a trip the measurement against its limit ("wrist force 31.2 N > 25 N while moving
  /// toward the human (SF_force)"); otherwise what slows the robot or forbids closing, or "".
  std::string reason;
  /// Multiplies every commanded velocity: 0 on a trip (and before the first evaluation);
  /// otherwise min(separation ramp, 004's slow-down while the target is not seen).
  double speed_scale = 0.0;
  /// The gripper must not close (SF_hand, unknown fingers, or any trip).
  bool forbid_close = true;
  /// A trip that still allows an explicit retreat away from the human (see GuardedRobot).
  bool retreat_allowed = false;
  /// An SF_force trip whose push is still known (a finite reading, not saturated) while the
  /// link gives fresh states: the guard lets the tool give way along that push
  /// (GuardedRobot::relieve), so that a protective stop does not hold the arm rigid against a
  /// person who goes on pressing (ISO/TS 15066 §5.5.5: after a contact the person must be able
  /// to free themselves; Haddadin et al. 2008's reflex reaction instead of a rigid stop).
  bool relief_allowed = false;
  /// The unit direction toward the human used this cycle; zero when unknown.
  Eigen::Vector3d u_world_toward_human = Eigen::Vector3d::Zero();

  // Measurements of this cycle, for the episode log (min_body_distance_m, max_wrist_force_n).
  /// Camera to the nearest counted body point; +inf when none is in view.
  double body_distance_m = 0.0;
  /// That point's horizontal distance from the robot base's axis; +inf when none.
  double body_base_distance_m = 0.0;
  /// How fast the commanded tcp velocity closes on that point (m/s, negative: away); 0 when
  /// none is in view, NaN for a non-finite command.
  double body_closing_speed_m_s = 0.0;
  double force_n = 0.0;  ///< |tared tool force|.
  /// The tared tool force itself (world frame); NaN when the reading is not finite.
  Eigen::Vector3d f_world = Eigen::Vector3d::Zero();
  double force_limit_n = 0.0;  ///< The SF_force limit that applied to this cycle's motion.
  bool moving_toward_human = false;
  std::uint64_t cycle = 0;  ///< Evaluations since construction.
};

class SafetySupervisor {
 public:
  /// The settings are checked (checkSettings): see settingsNotes() for what was clamped.
  explicit SafetySupervisor(const SafetySettings& settings = {});

  /// Judges one control cycle. The returned reference is the one the GuardedRobot accepts; it
  /// stays valid (and changes with every call) for the supervisor's lifetime.
  const SafetyVerdict& evaluate(const SafetyInputs& inputs);
  /// Releases a latched trip and restarts the watchdog clocks from the next evaluation.
  /// Trip counts are kept (they belong to the episode log).
  void reset();

  const SafetyVerdict& verdict() const { return verdict_; }
  bool tripped() const { return verdict_.trip != Trip::None; }
  const SafetySettings& settings() const { return settings_; }
  const std::vector<std::string>& settingsNotes() const { return notes_; }
  /// How many times a trip of this kind was latched; totalTrips() over all kinds.
  int tripCount(Trip trip) const { return trip_counts_[static_cast<int>(trip)]; }
  int totalTrips() const;

 private:
  /// Writes the reason (printf-style) into the verdict without allocating.
  void say(const char* fmt, ...) __attribute__((format(printf, 2, 3)));
  void latch(Trip trip);
  /// The first check that fails, with its reason written; Trip::None when all pass.
  Trip firstFailure(const SafetyInputs& in, double body_distance_m, bool body_invalid);

  SafetySettings settings_;
  std::vector<std::string> notes_;
  SafetyVerdict verdict_;
  std::array<int, kTripKinds> trip_counts_{};
  bool armed_ = false;          ///< Set by the first evaluation after construction or reset().
  double armed_at_s_ = 0.0;     ///< Its time: every watchdog counts from here at the latest.
  double last_answer_s_ = 0.0;  ///< When the link last answered.
};

}  // namespace handover::safety
