#pragma once
// A tracked person as a Kinect-style skeleton tracker reports it (003 §II: "a 14-point skeleton
// outlining a human's pose"), and the seam a tracker sits behind. Only the upper body and hips
// are kept (13 joints): knees and feet are behind the table in every scene this robot works in.
// World frame, metres. A real robot may have no tracker at all: code that uses a skeleton must
// work with std::nullopt (the pose cue is then absent, not false).

#include <Eigen/Core>
#include <optional>

namespace handover {

enum class BodySide { Left, Right };

/// One arm's joints; `hand_confidence` is the tracker's 0 (lost) … 1 (seen) for wrist and hand
/// (OpenNI reports 0, 0.5 "inferred" or 1): an occluded hand keeps its last or guessed position.
struct SkeletonArm {
  Eigen::Vector3d p_world_shoulder = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_elbow = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_wrist = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_hand = Eigen::Vector3d::Zero();
  double hand_confidence = 0.0;
};

struct Skeleton {
  double stamp_s = 0.0;  ///< When the tracker's depth frame was taken.
  bool tracked = false;  ///< False while the tracker has no user (then the joints are stale).
  Eigen::Vector3d p_world_head = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_neck = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_torso = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_hip_left = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_hip_right = Eigen::Vector3d::Zero();
  SkeletonArm left;
  SkeletonArm right;
  double confidence = 0.0;  ///< Of the whole user, 0 … 1.

  const SkeletonArm& arm(BodySide side) const { return side == BodySide::Left ? left : right; }
  SkeletonArm& arm(BodySide side) { return side == BodySide::Left ? left : right; }
};

/// Whatever tracks people: a Kinect's skeleton tracker, the simulator's, or nothing.
class SkeletonSource {
 public:
  virtual ~SkeletonSource() = default;
  /// The newest skeleton at or before `now_s`; std::nullopt when no user is tracked.
  virtual std::optional<Skeleton> latest(double now_s) = 0;
};

}  // namespace handover
