#pragma once
// Why the safety supervisor stopped the robot. A trip is latched until the supervisor is reset:
// it means protective stop, then cancel or retreat (000 §3D: "the task will be cancelled").

#include <string_view>

namespace handover::safety {

enum class Trip {
  None,        ///< All safety features are zero (000 §3D).
  Body,        ///< SF_body: a body point outside the handover zone is too close.
  Hand,        ///< SF_hand: fingers lie across the grasp area while the gripper would close.
  Force,       ///< SF_force: the tool force exceeds the limit for the motion.
  VisionLost,  ///< 004 §VI-A: the target unseen past the time-out, or no camera frames.
  StaleState,  ///< The link answers, but the robot state it gives is old (watchdog).
  LinkLost,    ///< The link has not answered for longer than the watchdog allows.
};

inline constexpr int kTripKinds = 7;

/// The episode outcome name of DESIGN.md ("safety_body", …, "link_lost"); "" for None.
/// StaleState is reported as "link_lost": to the task both mean the robot cannot be trusted.
std::string_view tripName(Trip trip);

/// True when a trip still allows an explicit retreat away from the human: the robot's state is
/// fresh, so it is known where the tool is and which way is away. Not for the link trips.
constexpr bool tripAllowsRetreat(Trip trip) {
  return trip == Trip::Body || trip == Trip::Hand || trip == Trip::Force ||
         trip == Trip::VisionLost;
}

}  // namespace handover::safety
