#pragma once
// The joint positions of the last cycles, to place a camera frame's pose at its exposure time:
// a frame arrives after its exposure (the camera's and the link's latency), and the arm has
// moved since. Fixed capacity, no allocation per cycle.

#include <array>
#include <cstddef>
#include <utility>

#include "engine/robot/robot_link.h"

namespace handover::task {

class JointHistory {
 public:
  /// 512 samples: 2.05 s at the 4 ms control cycle (EngineSettings::control_period_s), well
  /// over the frame latency of a Kinect on a real link (~0.1 s) and the vision processing.
  static constexpr std::size_t kCapacity = 512;

  void clear() { count_ = next_ = 0; }

  void record(double stamp_s, const Vector6d& q) {
    samples_[next_] = {stamp_s, q};
    next_ = (next_ + 1) % kCapacity;
    count_ = count_ < kCapacity ? count_ + 1 : kCapacity;
  }

  /// The newest sample at or before `stamp_s`; `fallback` (the current q) when there is none.
  Vector6d at(double stamp_s, const Vector6d& fallback) const {
    Vector6d best = fallback;
    double best_t = -1e18;
    for (std::size_t i = 0; i < count_; ++i) {
      const auto& [t, q] = samples_[i];
      if (t <= stamp_s + 1e-9 && t > best_t) {
        best_t = t;
        best = q;
      }
    }
    return best;
  }

 private:
  std::array<std::pair<double, Vector6d>, kCapacity> samples_{};
  std::size_t count_ = 0, next_ = 0;
};

}  // namespace handover::task
