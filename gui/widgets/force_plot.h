#pragma once
// The tool's tared wrench over a sliding window, against the force thresholds in force:
// SF_force's limit for the current motion (000 §3D; it changes with the motion, DESIGN.md)
// and the 5 N into-the-palm close trigger (003 §IV-C). SF_force compares the magnitude |F|,
// so |F| is drawn beside the components. Torques on demand (context menu or legend).

#include <vector>

#include "gui/session/session_types.h"
#include "gui/widgets/plot_widget.h"

class QContextMenuEvent;

namespace handover::console {

class ForcePlot : public PlotWidget {
  Q_OBJECT

 public:
  /// `capacity`: samples kept (the default holds the 10 s window at 1 kHz with room to spare).
  explicit ForcePlot(QWidget* parent = nullptr, std::size_t capacity = 12000);

  /// New samples, oldest first. The newest sample's force_limit_n moves the SF_force lines.
  void appendSamples(const std::vector<PlotSample>& samples);
  void setShowTorques(bool show);
  bool showTorques() const;

  /// The series, in append order.
  enum SeriesIndex { kFx = 0, kFy, kFz, kForceNorm, kTx, kTy, kTz };
  /// Threshold ids.
  enum ThresholdId { kLimitUpper = 0, kLimitLower = 1, kCloseTrigger = 2 };

  static constexpr double kDefaultWindowS = 10.0;

 signals:
  void showTorquesChanged(bool show);

 protected:
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  double limit_n_ = -1.0;  ///< The limit the lines show (−1: none yet).
};

}  // namespace handover::console
