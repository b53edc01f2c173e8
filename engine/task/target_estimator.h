#pragma once
// The engine's belief about the target, from what the robot gives: camera frames become percepts
// (each usable only once the detectors' time has passed, as on a real robot), placed through the
// engine's arm model at their exposure (004 §V: targets and the tcp are then seen through the
// same imperfect kinematics and its error cancels); the tracker keeps the target through short
// losses (004 §VI-A); the last sightings give a still hand's mean; the body tracker's hand is
// low-pass filtered. No robot commands, no safety decisions: it only estimates.

#include <array>
#include <optional>
#include <vector>

#include "engine/control/arm_model.h"
#include "engine/perception/perception.h"
#include "engine/robot/robot_link.h"
#include "engine/safety/safety_inputs.h"
#include "engine/task/engine_settings.h"
#include "engine/task/joint_history.h"
#include "engine/task/phase.h"
#include "engine/vision/tracking/target_tracker.h"

namespace handover::task {

/// Mean of the last sightings (~0.3 s at 30 Hz): a still hand's position without the per-frame
/// noise of vision; what the blind approach aims at.
class SightingMean {
 public:
  static constexpr int kMeanOf = 10;
  /// Forgets every sighting: the next mean is of sightings after this only.
  void clear() { count_ = next_ = 0; }
  /// Adds a sighting and returns the mean of the last kMeanOf.
  Eigen::Vector3d add(const Eigen::Vector3d& p_world);

 private:
  std::array<Eigen::Vector3d, kMeanOf> sightings_{};
  int count_ = 0, next_ = 0;
};

/// The arm a person holds out to the robot: the one whose hand is raised more from its
/// shoulder (a hand held out points forward, a resting one hangs down).
BodySide heldOutArm(const Skeleton& skeleton);

class TargetEstimator {
 public:
  TargetEstimator(perception::Perception& perception, const control::ArmModel& model,
                  const EngineSettings& settings);

  /// A new episode: no track, no history, no percepts in flight.
  void reset();
  /// Every robot state that arrived: the camera pose at a later frame's exposure needs it.
  void recordJoints(double stamp_s, const Vector6d& q) { history_.record(stamp_s, q); }
  /// The body tracker's newest skeleton (empty without a tracked user), and its hand filter.
  void readSkeleton(std::optional<Skeleton> skeleton, double dt_s);
  /// Perceives every frame the link has; each percept is usable vision_processing_s later.
  void readFrames(RobotLink& link, double now_s, const Vector6d& q_now);
  /// Applies the percepts whose processing time has passed to the target (and copies what the
  /// safety monitors read from them into `safety_in`, in order).
  void applyPercepts(double now_s, safety::SafetyInputs& safety_in);
  /// What the current phase wants perceived from the next frame; a new goal starts a new track.
  void setRequest(const perception::Request& request);

  const TargetView& target() const { return target_; }
  const std::optional<Skeleton>& skeleton() const { return skeleton_; }
  const perception::Request& request() const { return request_; }
  const CameraFrame& lastFrame() const { return frame_; }
  const perception::Percept* lastPercept() const {
    return have_percept_ ? &last_percept_ : nullptr;
  }
  /// The nearest body point seen from the camera over the episode (outcome's
  /// min_body_distance_m); empty while none was seen.
  std::optional<double> minBodyDistance() const { return min_body_distance_m_; }

 private:
  void applyPercept(const perception::Percept& p, safety::SafetyInputs& safety_in);
  void refreshTarget();

  perception::Perception& perception_;
  const control::ArmModel& model_;
  const EngineSettings& settings_;
  vision::TargetTracker tracker_;
  JointHistory history_;
  control::ArmData frame_arm_;

  CameraFrame frame_;
  perception::Request request_;
  struct Pending {
    double ready_s;
    perception::Percept percept;
  };
  std::vector<Pending> pending_;
  perception::Percept last_percept_;
  bool have_percept_ = false;
  double fingers_seen_s_ = -1e9;
  TargetView target_;
  SightingMean sightings_;
  std::optional<Skeleton> skeleton_;
  std::optional<BodySide> skeleton_side_;  ///< The arm held out to the robot.
  std::optional<double> min_body_distance_m_;
};

}  // namespace handover::task
