#pragma once
// 003 §III-B: impending handoff = the human is in a handoff pose (§III-B.1, from the skeleton)
// and holds an object (§III-B.2, from the held-object SVM). The pose cues, all required:
//  1) the human is near the robot;
//  2) the shoulder→hand vector points at the robot's hand or upper body (Fig. 4);
//  3) the elbow is bent: α ≤ α_max ≡ 150°;
// held for 5 consecutive skeleton frames, against momentary handoff-like postures.
// Either cue may be absent (no skeleton tracker, no classifier): then it is reported absent and
// the decision rests on the cues that are there; with neither, there is no handoff.

#include <Eigen/Core>
#include <numbers>
#include <optional>
#include <string>

#include "engine/robot/skeleton.h"
#include "engine/vision/herb/held_object_classifier.h"

namespace handover::vision::herb {

struct HandoffIntentParams {
  /// Cue 1: torso within this horizontal distance of the robot's upper body. 003 gives no
  /// number; an arm's length plus a step (the human stands ~1.1 m from our robot's base).
  double near_m = 1.5;
  /// Cue 2: angle between shoulder→hand and shoulder→(robot hand or upper body). 003 gives no
  /// number; 30° lets the hand point at the robot's hand anywhere in its gripper's reach.
  double max_pointing_angle_rad = 30.0 * std::numbers::pi / 180.0;
  /// Cue 3: 003's α_max = 150°; a straight arm (180°) is pointing or waving, not handing.
  double max_elbow_angle_rad = 150.0 * std::numbers::pi / 180.0;
  int consecutive_frames = 5;        ///< 003: 5 consecutive frames (1 s at its 5 fps).
  double min_hand_confidence = 0.5;  ///< An occluded hand (confidence 0) is no pose.
};

/// Where the robot is, from its kinematics.
struct RobotBodyPoints {
  Eigen::Vector3d p_world_hand = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_upper_body = Eigen::Vector3d(0.0, 0.0, 0.5);
};

struct HandoffIntent {
  double stamp_s = 0.0;
  bool pose_cue_available = false;  ///< A tracked skeleton was given.
  bool object_cue_available = false;
  // The pose cues of the better arm in the newest skeleton.
  BodySide side = BodySide::Right;
  bool near = false, pointing = false, elbow_bent = false;
  double distance_m = 0.0, pointing_angle_rad = 0.0, elbow_angle_rad = 0.0;
  bool in_pose = false;        ///< All three cues in this skeleton frame.
  int consecutive = 0;         ///< Skeleton frames in a row in pose.
  bool pose_detected = false;  ///< consecutive ≥ consecutive_frames.
  bool object_held = false;
  std::string held_label;
  bool handoff = false;  ///< Every available cue says so, and at least one is available.
  std::string reason;    ///< What is missing or absent, for logs.
};

/// Elbow angle α at the elbow between the upper arm and the forearm (π = straight).
double elbowAngle(const SkeletonArm& arm);

class HandoffIntentDetector {
 public:
  explicit HandoffIntentDetector(const HandoffIntentParams& params = {}) : params_(params) {}

  /// One decision. A skeleton counts once per stamp (a repeated one does not add a frame); a
  /// missing or untracked skeleton breaks the run of pose frames.
  HandoffIntent update(double now_s, const std::optional<Skeleton>& skeleton,
                       const RobotBodyPoints& robot,
                       const std::optional<HeldObjectPrediction>& held = std::nullopt);
  void reset();
  const HandoffIntentParams& params() const { return params_; }

 private:
  HandoffIntentParams params_;
  int consecutive_ = 0;
  std::optional<double> last_stamp_s_;
  bool last_in_pose_ = false;
};

}  // namespace handover::vision::herb
