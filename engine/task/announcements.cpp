#include "engine/task/announcements.h"

namespace handover::task {
namespace announce {

const char* forTrip(safety::Trip trip) {
  switch (trip) {
    case safety::Trip::Body:
      return kTooClose;
    case safety::Trip::Hand:
      return kFingersInGrip;
    case safety::Trip::Force:
      return kTouchedSomething;
    case safety::Trip::VisionLost:
      return kCannotSeeYou;
    case safety::Trip::StaleState:
    case safety::Trip::LinkLost:
      return kConnectionLost;
    case safety::Trip::None:
      break;
  }
  return nullptr;
}

const char* forFailure(std::string_view failure) {
  struct Entry {
    std::string_view failure;
    const char* text;
  };
  // Trips name their outcome by safety::tripName; the rest are the phases' failures.
  static constexpr Entry kTable[] = {
      {"timeout", kTimeout},
      {"dropped", kCouldNotHold},
      {"not_graspable", kCannotGrip},
      {"not_found", kCannotFind},
      {"safety_body", kTooClose},
      {"safety_hand", kFingersInGrip},
      {"safety_force", kTouchedSomething},
      {"vision_lost", kCannotSeeYou},
      {"link_lost", kConnectionLost},
      {"cancelled", kCancelled},
      {"emergency_stop", kEmergencyStop},
  };
  for (const Entry& e : kTable)
    if (e.failure == failure)
      return e.text;
  return nullptr;
}

const std::vector<const char*>& allFailures() {
  static const std::vector<const char*> all{
      "timeout",      "dropped",     "not_graspable", "not_found", "safety_body",   "safety_hand",
      "safety_force", "vision_lost", "link_lost",     "cancelled", "emergency_stop"};
  return all;
}

}  // namespace announce

const std::vector<const char*>& allAnnouncements() {
  using namespace announce;
  static const std::vector<const char*> all{
      kHoldObjectOut, kSeeObjectKeepStill, kHaveItLetGo,      kPuttingItAway,  kLookingForObject,
      kBringingIt,    kHoldHandOut,        kSeeHandKeepStill, kHereItIsTakeIt, kGoingHome,
      kDone,          kTryAgain,           kTooClose,         kFingersInGrip,  kTouchedSomething,
      kCannotSeeYou,  kConnectionLost,     kEmergencyStop,    kCancelled,      kTimeout,
      kCouldNotHold,  kCannotGrip,         kCannotFind};
  return all;
}

}  // namespace handover::task
