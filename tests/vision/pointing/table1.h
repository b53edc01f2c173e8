#pragma once
// 002 Table 1's protocol on simulator data: for each finger inclination θ and distance d, N
// pointing gestures (seeds: each its own aiming error, tremor and sensor noise); a trial
// succeeds when the estimated object position is within 30 px of the true one (002 §4.3).

#include <string>
#include <vector>

#include "engine/vision/pointing/pointing_detector.h"

namespace handover::test {

struct Table1Cell {
  double theta_deg = 180.0;
  double d_m = 0.10;
  int trials = 0;
  int successes = 0;
  int objects_found = 0;
  std::vector<double> errors_px;  ///< Per trial with an object found.
};

struct Table1 {
  std::string detector;  ///< Which detector settings.
  std::vector<Table1Cell> cells;
  double rate(double theta_deg, double d_m) const;
};

inline constexpr double kSuccessRadiusPx = 30.0;  // 002: the cube is ~60 px wide

struct DetectorVariant {
  std::string name;
  vision::PointingParams params;
};

/// One table per detector variant, all from the same frames.
std::vector<Table1> measureTable1(const std::vector<double>& thetas_deg,
                                  const std::vector<double>& ds_m, int trials,
                                  const std::vector<DetectorVariant>& variants);
/// The default detector (direction from the skin within 5 cm of the tip) and 002 as written
/// (from the hand's centre), in that order.
std::vector<DetectorVariant> table1Variants();
void printTable1(const Table1& table);

}  // namespace handover::test
