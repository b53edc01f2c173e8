#include "engine/safety/separation_scale.h"

#include <cmath>

namespace handover::safety {

double separationSpeedScale(double distance_m, double d_stop_m, double d_full_m, double min_scale) {
  if (std::isnan(distance_m)) {
    return min_scale;
  }
  if (distance_m >= d_full_m) {
    return 1.0;
  }
  if (distance_m <= d_stop_m) {
    return min_scale;
  }
  const double t = (distance_m - d_stop_m) / (d_full_m - d_stop_m);  // d_full > d_stop here
  return min_scale + (1.0 - min_scale) * t;
}

}  // namespace handover::safety
