#include "gui/widgets/force_plot.h"

#include <QContextMenuEvent>
#include <QMenu>
#include <array>
#include <cmath>

#include "engine/control/close_trigger.h"

namespace handover::console {

namespace {
const QColor kLimitColour(0xc0, 0x10, 0x10);
const QColor kTriggerColour(0x10, 0x80, 0x30);
}  // namespace

ForcePlot::ForcePlot(QWidget* parent, std::size_t capacity) : PlotWidget(capacity, parent) {
  addSeries(tr("Fx"), QColor(0xd6, 0x27, 0x28));
  addSeries(tr("Fy"), QColor(0x2c, 0xa0, 0x2c));
  addSeries(tr("Fz"), QColor(0x1f, 0x77, 0xb4));
  addSeries(tr("|F|"), QColor(0x20, 0x20, 0x20));
  addSeries(tr("Tx"), QColor(0xff, 0x7f, 0x0e), Axis::Right);
  addSeries(tr("Ty"), QColor(0x94, 0x67, 0xbd), Axis::Right);
  addSeries(tr("Tz"), QColor(0x8c, 0x56, 0x4b), Axis::Right);
  setWindow(kDefaultWindowS);
  setAxis(Axis::Left, tr("force (N)"));
  setAxis(Axis::Right, tr("torque (N m)"));
  setAutoY(true, Axis::Left);
  setAutoY(true, Axis::Right);
  setAutoYInclude(-0.5, 0.5, Axis::Right);
  // 003 §IV-C: a force into the palm above 5 N closes the hand. Fixed: it does not depend on
  // the motion. Drawn on the force axis, where the into-the-palm force is one of the curves'
  // components (or below |F|).
  const double trigger_n = control::CloseTriggerSettings{}.palm_force_n;
  setThreshold(kCloseTrigger, trigger_n, kTriggerColour,
               tr("close trigger %1 N").arg(trigger_n, 0, 'g', 3));
  for (int i = kTx; i <= kTz; ++i) {
    setSeriesVisible(i, false);
  }
  connect(this, &PlotWidget::seriesVisibilityChanged, this, [this](int series, bool) {
    if (series >= kTx && series <= kTz) {
      emit showTorquesChanged(showTorques());
    }
  });
}

void ForcePlot::appendSamples(const std::vector<PlotSample>& samples) {
  for (const PlotSample& s : samples) {
    const auto& w = s.wrench;
    const float norm = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    const std::array<float, 7> values{w[0], w[1], w[2], norm, w[3], w[4], w[5]};
    append(s.t_s, values);
  }
  if (samples.empty()) {
    return;
  }
  // 000 §3D: SF_force's limit depends on the motion (toward the human, free, contact); the
  // lines show the one of the newest cycle. The label changes only with the value.
  const double limit = samples.back().force_limit_n;
  if (limit != limit_n_ && std::isfinite(limit) && limit > 0.0) {
    limit_n_ = limit;
    setThreshold(kLimitUpper, limit, kLimitColour, tr("SF_force limit %1 N").arg(limit, 0, 'g', 3));
    setThreshold(kLimitLower, -limit, kLimitColour, QString());
  } else if (!(limit > 0.0) && limit_n_ >= 0.0) {
    // No limit reported (no motion yet): no line rather than a stale one.
    limit_n_ = -1.0;
    removeThreshold(kLimitUpper);
    removeThreshold(kLimitLower);
  }
}

void ForcePlot::setShowTorques(bool show) {
  if (show == showTorques() && seriesVisible(kTx) == seriesVisible(kTz)) {
    return;
  }
  for (int i = kTx; i <= kTz; ++i) {
    setSeriesVisible(i, show);
  }
  emit showTorquesChanged(show);
}

bool ForcePlot::showTorques() const {
  return seriesVisible(kTx) || seriesVisible(kTy) || seriesVisible(kTz);
}

void ForcePlot::contextMenuEvent(QContextMenuEvent* event) {
  QMenu menu(this);
  QAction* torques = menu.addAction(tr("Show torques"));
  torques->setCheckable(true);
  torques->setChecked(showTorques());
  connect(torques, &QAction::toggled, this, &ForcePlot::setShowTorques);
  menu.exec(event->globalPos());
}

}  // namespace handover::console
