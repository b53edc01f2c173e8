#pragma once
// Measurement model of the JR3 120M50A: gaussian noise per axis, then saturation at the range,
// as a real sensor clips before its amplifier noise would matter. Seeded, so runs repeat.

#include <cstdint>
#include <random>

#include "engine/robot/spatial.h"
#include "sim/physics/arm_params.h"

namespace handover::sim {

class FtSensorModel {
 public:
  FtSensorModel(const FtSensorParams& params, std::uint64_t seed);

  /// Draws fresh noise on every call: call once per physics step.
  Wrench measure(const Wrench& truth);
  /// Clips each component to ±force_range_n / ±torque_range_nm.
  Wrench saturate(const Wrench& w) const;

 private:
  FtSensorParams params_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
};

}  // namespace handover::sim
