#pragma once
// Speed and separation monitoring, simplified (ISO/TS 15066 §5.5.4): the closer a person, the
// slower the robot. Linear between the stop distance and the full-speed distance.

namespace handover::safety {

/// 1 at or beyond `d_full_m`; `min_scale` at or below `d_stop_m`; linear in between. +inf
/// (no body in view) gives 1; NaN gives `min_scale` (unknown is treated as close). d_full ≥ d_stop.
double separationSpeedScale(double distance_m, double d_stop_m, double d_full_m, double min_scale);

}  // namespace handover::safety
