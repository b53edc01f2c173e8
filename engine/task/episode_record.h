#pragma once
// What one episode said and did, as the outside world reads it: the events since the last
// drain (phase changes, status, errors, announcements) and the outcome of DESIGN.md. The
// engine's parts write into it; nothing in it decides anything.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/task/engine_events.h"

namespace handover::task {

struct EngineOutcome {
  bool finished = false;
  bool success = false;
  std::string failure;  ///< DESIGN.md outcome name; empty on success.
  std::string detail;
  double started_s = 0.0;
  double duration_s = 0.0;
  std::vector<std::pair<std::string, double>> phase_durations_s;
  std::optional<double> grasp_error_m;  ///< The engine's own estimate, tcp to target at close.
  /// How much higher than the perceived grasp point the engine grasped, after a blocked
  /// approach (Blackboard::grasp_raise_m) or for a grasp pitched over the giver's hand
  /// (Blackboard::grasp_lift_m): 0 when it took the point as perceived.
  double grasp_raise_m = 0.0;
  double max_wrist_force_n = 0.0;  ///< Largest tared tool force.
  std::optional<double> min_body_distance_m;
  int safety_stops = 0;
  std::vector<std::string> announcements;  ///< English source strings, in order.
};

class EpisodeRecord {
 public:
  /// A new episode starts at `now_s`; events not yet drained stay queued.
  void begin(double now_s) {
    outcome_ = {};
    outcome_.started_s = now_s;
  }
  void post(EngineEvent::Kind kind, double now_s, const char* phase, std::string text,
            EngineEvent::Priority priority = EngineEvent::Priority::Normal) {
    events_.push_back({kind, now_s, phase, std::move(text), priority});
  }
  /// Says `text` (an English source string, or nullptr for nothing) and keeps it in order.
  void announce(double now_s, const char* phase, const char* text,
                EngineEvent::Priority priority = EngineEvent::Priority::Normal) {
    if (!text)
      return;
    outcome_.announcements.emplace_back(text);
    post(EngineEvent::Kind::Announcement, now_s, phase, text, priority);
  }
  void phaseRan(const char* name, double duration_s) {
    outcome_.phase_durations_s.emplace_back(name, duration_s);
  }
  EngineOutcome& outcome() { return outcome_; }
  const EngineOutcome& outcome() const { return outcome_; }
  /// Events since the last call, oldest first.
  EventQueue drainEvents() {
    EventQueue out;
    out.swap(events_);
    return out;
  }

 private:
  EngineOutcome outcome_;
  EventQueue events_;
};

}  // namespace handover::task
