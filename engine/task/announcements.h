#pragma once
// Every text the engine can say (000 §3: the robot "will announce the current phase (what it
// is going to do), the status of the operation or whether some errors have occurred"), in one
// place so that a test can check that each has a translation and a voice can be tried on all
// of them. English source strings marked for Qt Linguist in context "Announcement"; the engine
// never translates, the voice and the console do with
// QCoreApplication::translate("Announcement", text).

#include <QtGlobal>
#include <string_view>
#include <vector>

#include "engine/safety/trip.h"

namespace handover::task::announce {

// --- Phases: what the robot is going to do (000 Fig. 3) -------------------------------------
// From the human.
inline constexpr const char* kHoldObjectOut =
    QT_TRANSLATE_NOOP("Announcement", "Please hold the object out to me.");
inline constexpr const char* kSeeObjectKeepStill =
    QT_TRANSLATE_NOOP("Announcement", "I see it. Please keep your hand still.");
inline constexpr const char* kHaveItLetGo =
    QT_TRANSLATE_NOOP("Announcement", "I have it. You can let go.");
inline constexpr const char* kPuttingItAway =
    QT_TRANSLATE_NOOP("Announcement", "Thank you. I am putting it away.");
// To the human.
inline constexpr const char* kLookingForObject =
    QT_TRANSLATE_NOOP("Announcement", "I am looking for the object.");
inline constexpr const char* kBringingIt =
    QT_TRANSLATE_NOOP("Announcement", "I have the object. I am bringing it to you.");
inline constexpr const char* kHoldHandOut =
    QT_TRANSLATE_NOOP("Announcement", "Please hold out your open hand.");
inline constexpr const char* kSeeHandKeepStill =
    QT_TRANSLATE_NOOP("Announcement", "I see your hand. Please keep it still.");
inline constexpr const char* kHereItIsTakeIt =
    QT_TRANSLATE_NOOP("Announcement", "Here it is. Please take it.");
// Both.
inline constexpr const char* kGoingHome =
    QT_TRANSLATE_NOOP("Announcement", "I am going back to my place.");

// --- Status ---------------------------------------------------------------------------------
/// The episode ended well (the robot is home).
inline constexpr const char* kDone = QT_TRANSLATE_NOOP("Announcement", "Done.");
/// A phase goes back to an earlier one (the hand moved, the target was lost for a moment).
inline constexpr const char* kTryAgain = QT_TRANSLATE_NOOP("Announcement", "Let me try again.");

// --- Errors: one per failure outcome (DESIGN.md "Outcome of one episode") ---------------------
inline constexpr const char* kTooClose =
    QT_TRANSLATE_NOOP("Announcement", "Stop. You are too close to me. I am moving back.");
inline constexpr const char* kFingersInGrip = QT_TRANSLATE_NOOP(
    "Announcement", "Stop. Your fingers are where I would grip. I will not close.");
inline constexpr const char* kTouchedSomething =
    QT_TRANSLATE_NOOP("Announcement", "Stop. I touched something. I am moving back.");
inline constexpr const char* kCannotSeeYou =
    QT_TRANSLATE_NOOP("Announcement", "I cannot see you any more. I am stopping.");
inline constexpr const char* kConnectionLost =
    QT_TRANSLATE_NOOP("Announcement", "The connection to the robot is lost. Stopped.");
inline constexpr const char* kEmergencyStop =
    QT_TRANSLATE_NOOP("Announcement", "Emergency stop. The robot has stopped.");
inline constexpr const char* kCancelled =
    QT_TRANSLATE_NOOP("Announcement", "Cancelled. I am stopping.");
inline constexpr const char* kTimeout =
    QT_TRANSLATE_NOOP("Announcement", "This is taking too long. I am stopping.");
inline constexpr const char* kCouldNotHold =
    QT_TRANSLATE_NOOP("Announcement", "I could not hold the object. I am stopping.");
inline constexpr const char* kCannotGrip =
    QT_TRANSLATE_NOOP("Announcement", "I cannot grip this object. I am stopping.");
inline constexpr const char* kCannotFind =
    QT_TRANSLATE_NOOP("Announcement", "I cannot find it. I am stopping.");

/// What the robot says when a safety feature trips (000 §3D); nullptr for Trip::None.
const char* forTrip(safety::Trip trip);

/// What the robot says for a failure outcome ("timeout", "dropped", "safety_body", …,
/// "emergency_stop"); nullptr for an empty (successful) or unknown outcome.
const char* forFailure(std::string_view failure);

/// The failure outcomes the engine can end with, as DESIGN.md names them.
const std::vector<const char*>& allFailures();

}  // namespace handover::task::announce

namespace handover::task {

/// Every announcement the engine can make, each once (the constants above, in that order).
const std::vector<const char*>& allAnnouncements();

}  // namespace handover::task
