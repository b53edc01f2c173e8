#pragma once
// What the engine tells the outside world: phase changes, status, errors and announcements.
// Announcement texts are English source strings marked for Qt Linguist (context
// "Announcement"); the voice and the console translate them with
// QCoreApplication::translate("Announcement", text) — the engine itself never translates.

#include <QtGlobal>
#include <string>
#include <vector>

namespace handover::task {

struct EngineEvent {
  enum class Kind { PhaseChanged, Status, Error, Announcement, SafetyTrip };
  enum class Priority { Normal, Urgent };  ///< Urgent: a voice interrupts whatever it says.
  Kind kind = Kind::Status;
  double stamp_s = 0.0;
  std::string phase;  ///< The phase it belongs to.
  std::string text;   ///< English; for announcements an untranslated source string.
  Priority priority = Priority::Normal;
};

/// Events since the last drain, in order; the engine appends, the owner drains.
using EventQueue = std::vector<EngineEvent>;

}  // namespace handover::task
