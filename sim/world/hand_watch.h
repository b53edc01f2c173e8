#pragma once
// When the person feels watched: HumanSenses::robot_camera_faces_hand, which a hide timed from
// "after the robot looks" (HiddenParams::after_robot_looks) waits for.

#include <Eigen/Core>

namespace handover::sim {

/// The robot watches the hand once its camera has faced the hand, moving no faster than a
/// camera that follows a held-out hand, for a dwell in a row. A camera carried past at
/// transport speed (0.25 m/s), or a glance shorter than the dwell, is not watching.
///
/// "Still" (below 2 cm/s) was the rule before: a robot that tracks the hand and goes straight
/// into its approach never holds that still, so the hide never came (population 2026: 7 of 12
/// hidden-long draws ended in success where they expected vision_lost, the person never hid).
class HandWatch {
 public:
  /// A camera following a held hand moves at most about as fast as the final approach (the
  /// engine's approach speed is 0.10 m/s; its step-zone tracking of a still hand is slower).
  static constexpr double kMaxWatchSpeed_m_s = 0.10;
  /// Nine camera frames at 30 Hz: longer than a sweep across the hand takes at transport speed.
  static constexpr double kDwell_s = 0.3;

  /// One step of dt_s with the camera at p_world_camera; faces: the hand is in its image and
  /// depth range. Returns whether the robot is watching the hand now.
  bool update(double dt_s, const Eigen::Vector3d& p_world_camera, bool faces) {
    const bool slow =
        started_ && (p_world_camera - last_p_world_camera_).norm() <= kMaxWatchSpeed_m_s * dt_s;
    started_ = true;
    last_p_world_camera_ = p_world_camera;
    watched_s_ = slow && faces ? watched_s_ + dt_s : 0.0;
    return watching();
  }
  bool watching() const { return watched_s_ >= kDwell_s - 1e-9; }

 private:
  bool started_ = false;
  Eigen::Vector3d last_p_world_camera_ = Eigen::Vector3d::Zero();
  double watched_s_ = 0.0;
};

}  // namespace handover::sim
