#include "gui/widgets/tracking_error_plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace handover::console {

namespace {
// Light enough that the curves stay readable on them, ordered green → red with the step size
// (000 Fig. 9: zone 0 "arrived", then small, middle and large steps).
constexpr std::array<QRgb, 4> kZoneColours{{0xffd9f2d9, 0xfff5f0c8, 0xfff9dfc0, 0xfff6cccc}};
}  // namespace

QColor TrackingErrorPlot::zoneColour(int zone) {
  return QColor::fromRgb(kZoneColours[static_cast<std::size_t>(std::clamp(zone, 0, 3))]);
}

TrackingErrorPlot::TrackingErrorPlot(QWidget* parent, const control::StepZoneSettings& zones,
                                     std::size_t capacity)
    : PlotWidget(capacity, parent) {
  addSeries(tr("error x"), QColor(0x1f, 0x5f, 0xbf));
  addSeries(tr("error y"), QColor(0xb0, 0x20, 0x80));
  addSeries(tr("tcp speed"), QColor(0x80, 0x80, 0x80), Axis::Right);
  setWindow(kDefaultWindowS);
  // Stored in SI, shown in mm and mm/s (the units of 000 Fig. 9).
  setAxis(Axis::Left, tr("visual error (mm)"), 1000.0);
  setAxis(Axis::Right, tr("tcp speed (mm/s)"), 1000.0);

  // The bands are symmetric about 0: a zone holds |error| between the previous zone's bound
  // and its own (000 §3C; the bounds are the engine's, step_zones.h). The last is unbounded.
  double inner = 0.0;
  double outermost_bound = 0.0;
  for (std::size_t i = 0; i < zones.zones.size(); ++i) {
    const double outer = zones.zones[i].max_error_m;
    const QColor colour = zoneColour(static_cast<int>(i));
    const QString label = tr("zone %1").arg(i);
    if (i == 0) {
      addBand(-outer, outer, colour, label);
    } else {
      addBand(inner, outer, colour, label);
      addBand(-outer, -inner, colour);
    }
    if (std::isfinite(outer)) {
      outermost_bound = outer;
    }
    inner = outer;
  }
  // The error axis fits the data but always shows every bounded zone, and a bit of the last.
  setAutoY(true, Axis::Left);
  setAutoYInclude(-outermost_bound * 1.2, outermost_bound * 1.2, Axis::Left);
  setAutoY(true, Axis::Right);
  setAutoYInclude(0.0, 0.1, Axis::Right);
}

void TrackingErrorPlot::appendSamples(const std::vector<PlotSample>& samples) {
  constexpr float kGap = std::numeric_limits<float>::quiet_NaN();
  for (const PlotSample& s : samples) {
    const bool target = s.zone >= 0;
    const std::array<float, 3> values{target ? s.err_x_m : kGap, target ? s.err_y_m : kGap,
                                      s.tcp_speed_mps};
    append(s.t_s, values);
  }
}

}  // namespace handover::console
