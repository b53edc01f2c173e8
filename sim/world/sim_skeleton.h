#pragma once
// The simulator's skeleton tracker: what a Kinect's user tracker would report about the
// simulated person (003 §II: 14-point skeleton at 30 Hz), with the tracker's faults that 003
// §III-A corrects for:
//  - lag: each joint follows the truth through a first-order low-pass (time constant τ), so a
//    hand moving at constant speed v is reported v·τ behind (003: the tracker lags fast motion);
//    a filter rather than a delay line because trackers smooth rather than delay, and because it
//    needs no history when it is polled less often than 30 Hz.
//  - noise: independent Gaussian noise per joint, axis and frame (a few cm), seeded;
//  - occlusion: a hand behind the back has confidence 0 and keeps its last position; hidden
//    long enough, the user is lost (latest() gives std::nullopt) until it is seen again.
// Deterministic for a seed and a call sequence. Poll it at 30 Hz for the lag to be faithful:
// frames missed between two polls are caught up at once with the truth of the later poll.

#include <array>
#include <cstdint>
#include <optional>
#include <random>

#include "engine/robot/skeleton.h"

namespace handover::sim {

class SimWorld;

struct SimSkeletonParams {
  double rate_hz = 30.0;               ///< Kinect skeleton frame rate (003 §II).
  double lag_time_constant_s = 0.15;   ///< τ; 003 reports lag on fast motion (~0.1–0.2 s).
  double noise_sigma_m = 0.02;         ///< Per joint and axis, per frame.
  double hand_hidden_behind_m = 0.08;  ///< Hand this far behind the torso centre: occluded.
  double lose_user_after_s = 0.5;      ///< Hand occluded this long: the user is lost.
  double reacquire_after_s = 0.3;      ///< Seen again this long: tracked again.
  std::uint64_t seed = 1;
};

class SimSkeletonSource final : public SkeletonSource {
 public:
  explicit SimSkeletonSource(const SimWorld& world, const SimSkeletonParams& params = {});

  /// The tracker frame at or before `now_s` (the world's clock; catches up to world time).
  std::optional<Skeleton> latest(double now_s) override;
  /// The true joints now: no lag, no noise, confidence 1 (ground truth for tests).
  Skeleton truth() const;
  const SimSkeletonParams& params() const { return params_; }

  static constexpr int kJointCount = 13;

 private:
  using Joints = std::array<Eigen::Vector3d, kJointCount>;
  void runFrame(long frame, int frames_elapsed);
  bool activeHandHidden() const;

  const SimWorld& world_;
  SimSkeletonParams params_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  long last_frame_ = -1;
  bool filter_started_ = false;
  Joints filtered_{};
  double hidden_for_s_ = 0.0;
  double visible_for_s_ = 0.0;
  bool user_tracked_ = true;
  Skeleton output_;
};

}  // namespace handover::sim
