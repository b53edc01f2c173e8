#include "sim/scenario/motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace handover::sim {

namespace {
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

Eigen::Vector3d limitNorm(const Eigen::Vector3d& v, double max) {
  const double n = v.norm();
  return n > max ? Eigen::Vector3d(v * (max / n)) : v;
}
}  // namespace

Rng::Rng(std::uint64_t seed, std::uint64_t stream) : state_(mix(seed) ^ mix(~stream)) {}

std::uint64_t Rng::next() {
  state_ += 0x9e3779b97f4a7c15ULL;
  return mix(state_);
}

double Rng::uniform() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

double Rng::uniform(double lo, double hi) {
  return lo + (hi - lo) * uniform();
}

Eigen::Vector3d Rng::insideBall(double radius) {
  // Rejection sampling: uniform in the ball, and the draw count stays deterministic.
  for (;;) {
    const Eigen::Vector3d v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    if (v.squaredNorm() <= 1.0)
      return v * radius;
  }
}

PalmFollower::PalmFollower(const Eigen::Vector3d& start, double omega, double max_accel_mps2)
    : position_(start), omega_(omega), max_accel_(max_accel_mps2) {}

const Eigen::Vector3d& PalmFollower::step(const Eigen::Vector3d& goal, double max_speed_mps,
                                          double dt_s) {
  if (!(dt_s > 0.0))
    return position_;
  // Sub-steps of ≤ 2 ms keep the explicit integration stable at any caller step.
  const int n = std::max(1, static_cast<int>(std::ceil(dt_s / 0.002)));
  const double h = dt_s / n;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d accel =
        limitNorm(omega_ * omega_ * (goal - position_) - 2.0 * omega_ * velocity_, max_accel_);
    velocity_ = limitNorm(velocity_ + accel * h, max_speed_mps);
    position_ += velocity_ * h;
  }
  return position_;
}

double RateLimited::step(double goal, double dt_s) {
  if (dt_s > 0.0)
    value_ += std::clamp(goal - value_, -rate_ * dt_s, rate_ * dt_s);
  return value_;
}

Tremor::Tremor(double amplitude_m, std::uint64_t seed) {
  Rng rng(seed, 0x7e3e0);
  for (auto& axis : axes_) {
    for (auto& c : axis) {
      // Two components of half the amplitude each: the peak sum never exceeds amplitude_m.
      c.amplitude = amplitude_m * 0.5 * rng.uniform(0.6, 1.0);
      c.omega = 2.0 * std::numbers::pi * rng.uniform(8.0, 12.0);
      c.phase = rng.uniform(0.0, 2.0 * std::numbers::pi);
    }
  }
}

Eigen::Vector3d Tremor::at(double t_s) const {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    for (const auto& c : axes_[static_cast<std::size_t>(i)]) {
      v[i] += c.amplitude * std::sin(c.omega * t_s + c.phase);
    }
  }
  return v;
}

}  // namespace handover::sim
