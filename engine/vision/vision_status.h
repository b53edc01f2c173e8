#pragma once
// vision_status of the vision→control packet (000 Eq. 1). The numbers are the wire values:
// they are what a controller on the other end of the paper's TCP link would receive.

#include <string_view>

namespace handover::vision {

enum class VisionStatus : int {
  /// The frame could not be used at all (empty, sizes differ, no valid depth); see `reason`.
  InvalidInput = -1,
  /// Nothing of the target was found in this frame.
  Lost = 0,
  /// A load-free hand was found; the point is its middle (000 Fig. 4d, 002's open palm).
  HandOnly = 1,
  /// An object carried by the hand was segmented from it; the point is Eq. 5's tracking point.
  ObjectSegmented = 2,
  /// A known object was found on a flat surface by its features (000 §3A, Fig. 6).
  ObjectOnSurface = 3,
  /// An object was pointed at (002 Fig. 8); the point is the pointed object's centre.
  ObjectPointedAt = 4,
  /// Vision lost the target; the point is a kinematic estimate plus the last vision offset
  /// (004 Eq. 3–4). Usable for a short while, at reduced speed.
  Degraded = 5,
};

/// Short stable name ("hand_only", …) used in JSON, CSV and logs. (Not `toString`: QTest
/// would find it by ADL and expect a char*.)
std::string_view statusName(VisionStatus status);
/// True when the packet's point may be servoed to (found now, or a degraded estimate).
constexpr bool hasTarget(VisionStatus s) {
  return s != VisionStatus::InvalidInput && s != VisionStatus::Lost;
}

}  // namespace handover::vision
