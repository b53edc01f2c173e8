#pragma once
// Small motion primitives of the human: a seeded random source that is identical on every
// platform, a speed-limited critically damped follower for the palm, a rate limiter for
// scalars (head, fingers) and the physiological tremor.

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace handover::sim {

/// SplitMix64: fully specified, so a seed gives the same numbers everywhere (the standard
/// library's distributions are implementation-defined and would not).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  /// A generator for one consumer, independent of the others drawing from the same seed.
  Rng(std::uint64_t seed, std::uint64_t stream);

  std::uint64_t next();
  double uniform();                      ///< [0, 1)
  double uniform(double lo, double hi);  ///< [lo, hi)
  Eigen::Vector3d insideBall(double radius);

 private:
  std::uint64_t state_;
};

/// Second-order critically damped motion toward a goal with speed and acceleration limits: a
/// hand starts and stops smoothly, never overshoots noticeably, and never exceeds human speeds.
class PalmFollower {
 public:
  /// omega: natural frequency (1/s): ~95 % of a step in 4.7/omega seconds.
  explicit PalmFollower(const Eigen::Vector3d& start, double omega = 10.0,
                        double max_accel_mps2 = 12.0);
  /// Advances by dt (sub-stepped for stability); returns the new position.
  const Eigen::Vector3d& step(const Eigen::Vector3d& goal, double max_speed_mps, double dt_s);
  const Eigen::Vector3d& position() const { return position_; }
  const Eigen::Vector3d& velocity() const { return velocity_; }

 private:
  Eigen::Vector3d position_;
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  double omega_;
  double max_accel_;
};

/// Moves a scalar toward a goal at a bounded rate (head yaw, finger closure).
class RateLimited {
 public:
  RateLimited(double value, double max_rate) : value_(value), rate_(max_rate) {}
  double step(double goal, double dt_s);
  double value() const { return value_; }

 private:
  double value_;
  double rate_;
};

/// Physiological tremor of a hand held still: per axis two sines of 8–12 Hz with seeded
/// frequencies and phases, peak amplitude ≤ `amplitude_m`. A function of time only, so it does
/// not depend on the step size.
class Tremor {
 public:
  Tremor(double amplitude_m, std::uint64_t seed);
  Eigen::Vector3d at(double t_s) const;

 private:
  struct Component {
    double amplitude, omega, phase;
  };
  std::array<std::array<Component, 2>, 3> axes_{};
};

}  // namespace handover::sim
