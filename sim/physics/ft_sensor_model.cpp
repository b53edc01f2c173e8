#include "sim/physics/ft_sensor_model.h"

#include <algorithm>

namespace handover::sim {

FtSensorModel::FtSensorModel(const FtSensorParams& params, std::uint64_t seed)
    : params_(params), rng_(seed) {}

Wrench FtSensorModel::measure(const Wrench& truth) {
  Wrench noisy = truth;
  for (Eigen::Index i = 0; i < 6; ++i) {
    const double sd = i < 3 ? params_.force_noise_sd_n : params_.torque_noise_sd_nm;
    noisy(i) += sd * unit_(rng_);
  }
  return saturate(noisy);
}

Wrench FtSensorModel::saturate(const Wrench& w) const {
  Wrench out;
  for (Eigen::Index i = 0; i < 6; ++i) {
    const double range = i < 3 ? params_.force_range_n : params_.torque_range_nm;
    out(i) = std::clamp(w(i), -range, range);
  }
  return out;
}

}  // namespace handover::sim
