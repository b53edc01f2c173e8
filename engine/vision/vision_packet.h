#pragma once
// The vision→control packet of 000 Eq. 1: [Obj_x, Obj_y, Obj_z, time_dif, vision_status].
// SI inside: the point is in metres in the optical frame of the camera that saw it.

#include <Eigen/Core>
#include <string>

#include "engine/vision/vision_status.h"

namespace handover::vision {

struct VisionPacket {
  /// Tracking point of the carried object, or middle of the load-free hand (000 Eq. 1, 5).
  Eigen::Vector3d p_camera_target = Eigen::Vector3d::Zero();
  /// Time between this frame and the previous one the detector processed (0 for the first).
  double time_dif_s = 0.0;
  VisionStatus status = VisionStatus::Lost;
};

/// What every detector returns besides its own details: the packet, and why it is not a hit.
struct DetectionBase {
  VisionPacket packet;
  double stamp_s = 0.0;  ///< Exposure time of the frame this came from.
  std::string reason;    ///< Empty on success; otherwise what was wrong or missing.
  bool found() const { return hasTarget(packet.status); }
};

}  // namespace handover::vision
