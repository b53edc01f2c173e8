#include "engine/vision/vision_status.h"

namespace handover::vision {

std::string_view statusName(VisionStatus status) {
  switch (status) {
    case VisionStatus::InvalidInput:
      return "invalid_input";
    case VisionStatus::Lost:
      return "lost";
    case VisionStatus::HandOnly:
      return "hand_only";
    case VisionStatus::ObjectSegmented:
      return "object_segmented";
    case VisionStatus::ObjectOnSurface:
      return "object_on_surface";
    case VisionStatus::ObjectPointedAt:
      return "object_pointed_at";
    case VisionStatus::Degraded:
      return "degraded";
  }
  return "unknown";
}

}  // namespace handover::vision
