#pragma once
// 000 Fig. 9: the visual error in x and y over time, on the step zones it falls in, with the
// robot's motion overlaid — the picture that shows the step-zone law at work (a large error
// moves the robot fast, zone 0 stops it).

#include <vector>

#include "engine/control/step_zones.h"
#include "gui/session/session_types.h"
#include "gui/widgets/plot_widget.h"

namespace handover::console {

class TrackingErrorPlot : public PlotWidget {
  Q_OBJECT

 public:
  /// `capacity`: samples kept (the default holds the 20 s window at 1 kHz with room to spare).
  explicit TrackingErrorPlot(QWidget* parent = nullptr, const control::StepZoneSettings& zones = {},
                             std::size_t capacity = 24000);

  /// New samples, oldest first. A sample without a target (zone −1) is a gap in both errors;
  /// the robot's speed is drawn all the same.
  void appendSamples(const std::vector<PlotSample>& samples);

  /// The series, in append order.
  enum SeriesIndex { kErrorX = 0, kErrorY = 1, kTcpSpeed = 2 };
  /// The band colour of zone `zone` (0–3): what the operator reads the error against.
  static QColor zoneColour(int zone);

  static constexpr double kDefaultWindowS = 20.0;
};

}  // namespace handover::console
