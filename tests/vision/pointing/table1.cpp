#include "tests/vision/pointing/table1.h"

#include <QtGlobal>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/vision/pointing/pointing_detector.h"
#include "tests/vision/pointing/pointing_fixture.h"

namespace handover::test {

double Table1::rate(double theta_deg, double d_m) const {
  for (const Table1Cell& c : cells) {
    if (std::abs(c.theta_deg - theta_deg) < 1e-9 && std::abs(c.d_m - d_m) < 1e-9)
      return c.trials > 0 ? static_cast<double>(c.successes) / c.trials : 0.0;
  }
  throw std::invalid_argument("no such cell in the table");
}

std::vector<DetectorVariant> table1Variants() {
  DetectorVariant finger{"from the finger's part of the hand (default) -> tip", {}};
  DetectorVariant hand{"002 literally: hand centre -> tip", {}};
  hand.params.direction_radius_m = hand.params.hand_radius_m;
  return {finger, hand};
}

std::vector<Table1> measureTable1(const std::vector<double>& thetas_deg,
                                  const std::vector<double>& ds_m, int trials,
                                  const std::vector<DetectorVariant>& variants) {
  std::vector<Table1> tables;
  std::vector<vision::PointingDetector> detectors;
  for (const DetectorVariant& v : variants) {
    tables.push_back({v.name, {}});
    detectors.emplace_back(v.params);
  }
  RgbdFrame frame;
  for (double theta : thetas_deg) {
    for (double d : ds_m) {
      for (Table1& t : tables)
        t.cells.push_back({theta, d, 0, 0, 0, {}});
      for (int i = 0; i < trials; ++i) {
        PointingSetup setup;
        setup.inclination_deg = theta;
        setup.distance_m = d;
        setup.seed = 1000 + static_cast<std::uint64_t>(i);
        // 002: "even if there is another object along the finger's direction".
        setup.distractor_id = 3;
        PointingScene ps(setup);
        ps.scene().world().renderSensedFrom(ps.T_world_camera(), frame);
        const Eigen::Vector2d truth = ps.targetPx();
        for (std::size_t k = 0; k < detectors.size(); ++k) {
          const vision::PointingResult& r = detectors[k].detect(frame);
          Table1Cell& cell = tables[k].cells.back();
          ++cell.trials;
          if (!r.object_found)
            continue;
          ++cell.objects_found;
          const double err =
              std::hypot(r.object_centroid_px.x - truth.x(), r.object_centroid_px.y - truth.y());
          cell.errors_px.push_back(err);
          cell.successes += err <= kSuccessRadiusPx;
        }
      }
    }
  }
  return tables;
}

void printTable1(const Table1& table) {
  qInfo(
      "002 Table 1 on simulator data, direction %s (success: object within %.0f px; paper: "
      "70/45/40 %% at d = 100 mm, 70/35/30 %% at 150 mm)",
      table.detector.c_str(), kSuccessRadiusPx);
  qInfo("  theta [deg]   d [mm]   trials   found   success   median error of found [px]");
  for (const Table1Cell& c : table.cells) {
    std::vector<double> e = c.errors_px;
    double median = -1.0;
    if (!e.empty()) {
      std::nth_element(e.begin(), e.begin() + static_cast<long>(e.size() / 2), e.end());
      median = e[e.size() / 2];
    }
    qInfo("  %11.0f   %6.0f   %6d   %5d   %6.0f %%   %.1f", c.theta_deg, 1000.0 * c.d_m, c.trials,
          c.objects_found, 100.0 * c.successes / std::max(1, c.trials), median);
  }
}

}  // namespace handover::test
