#pragma once
// Which announcement is said when: pure logic on a handed clock (unit-tested without audio).
//  - Speech never overlaps: one utterance at a time.
//  - An error (urgent) interrupts a phase announcement that is being said, and goes before
//    everything that waits; errors are said in order, none cuts another off (each may be the
//    one the person needs to hear).
//  - Repeats are merged: the text being said, waiting, or said within the repeat window is
//    not said again.
//  - A rate limit: normal announcements start at most one per min_interval_s; while one waits
//    a newer one replaces it (the hand wandering between zones says only where it is now).
//    Phase announcements queued before an error are dropped: they no longer hold.

#include <cstdint>
#include <deque>
#include <optional>
#include <string>

namespace handover::voice {

struct AnnouncerSettings {
  double min_interval_s = 1.5;
  double repeat_window_s = 5.0;
};

struct Utterance {
  std::uint64_t id = 0;  ///< Increasing; 0 is none.
  std::string text;      ///< The announcement's key (the engine's English source string).
  bool urgent = false;
};

class Announcer {
 public:
  /// What the voice must do now, in this order: cut off `interrupt`, then start `start`.
  struct Step {
    std::optional<Utterance> interrupt;
    std::optional<Utterance> start;
  };

  explicit Announcer(AnnouncerSettings settings = {}) : settings_(settings) {}

  void setSettings(const AnnouncerSettings& settings) { settings_ = settings; }
  const AnnouncerSettings& settings() const { return settings_; }

  /// An announcement arrives. False when it was merged into one already said or waiting.
  bool push(double now_s, const std::string& text, bool urgent);
  /// What to do now; call after push, after finished, and when nextDueS() comes.
  Step poll(double now_s);
  /// The current utterance has been played out (or could not be synthesised).
  void finished(double now_s);
  /// Drops the current utterance (the caller silences it) and all that waits (mute, stop).
  void clear();

  /// When a waiting announcement becomes due though nothing else happens (the rate limit).
  std::optional<double> nextDueS() const;
  const std::optional<Utterance>& current() const { return current_; }
  std::size_t waiting() const { return urgent_.size() + (normal_ ? 1 : 0); }
  int merged() const { return merged_; }  ///< Repeats not said again.
  int replaced() const {
    return replaced_;
  }  ///< Waiting ones a newer one replaced or an error dropped.

 private:
  bool recentlySaid(double now_s, const std::string& text) const;

  AnnouncerSettings settings_;
  std::optional<Utterance> current_;
  std::deque<Utterance> urgent_;
  std::optional<Utterance> normal_;  ///< At most one waits: the newest.
  std::uint64_t next_id_ = 1;
  double last_normal_start_s_ = -1e18;
  std::string last_text_;  ///< The last one started, and when.
  double last_text_s_ = -1e18;
  int merged_ = 0;
  int replaced_ = 0;
};

}  // namespace handover::voice
