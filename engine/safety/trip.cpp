#include "engine/safety/trip.h"

namespace handover::safety {

std::string_view tripName(Trip trip) {
  switch (trip) {
    case Trip::None:
      return "";
    case Trip::Body:
      return "safety_body";
    case Trip::Hand:
      return "safety_hand";
    case Trip::Force:
      return "safety_force";
    case Trip::VisionLost:
      return "vision_lost";
    case Trip::StaleState:
    case Trip::LinkLost:
      return "link_lost";
  }
  return "";
}

}  // namespace handover::safety
