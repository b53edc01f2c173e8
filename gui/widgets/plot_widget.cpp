#include "gui/widgets/plot_widget.h"

#include <QEvent>
#include <QFontMetrics>
#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <array>
#include <cmath>

namespace handover::console {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr int kTickLength = 4;
constexpr int kLegendSwatch = 14;
constexpr int kMaxTicks = 32;
// Rows far outside the plot are clamped (the painter clips them) so that a huge value cannot
// overflow the integer pixel coordinates; a few heights keep the slopes of lines that leave
// the plot nearly right.
constexpr int kRowClampHeights = 8;
constexpr int kRoundOffset = 1 << 24;

/// Decimals that show a tick step without trailing noise (step 0.05 → 2).
int decimalsFor(double step) {
  if (!(step > 0.0)) {
    return 0;
  }
  return std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 6);
}

}  // namespace

void decimateMinMax(std::span<const double> t_s, std::span<const float> values, double t0_s,
                    double t1_s, std::span<ColumnRange> columns) {
  for (ColumnRange& c : columns) {
    c = ColumnRange{};
  }
  const std::size_t n = std::min(t_s.size(), values.size());
  const std::size_t nc = columns.size();
  if (nc == 0 || n == 0 || !(t1_s > t0_s)) {
    return;
  }
  const double per_second = static_cast<double>(nc) / (t1_s - t0_s);
  // Only the visible window is scanned: the times are ascending.
  const auto first =
      std::lower_bound(t_s.begin(), t_s.begin() + static_cast<std::ptrdiff_t>(n), t0_s);
  bool pending_gap = false;
  for (std::size_t i = static_cast<std::size_t>(first - t_s.begin()); i < n; ++i) {
    const double t = t_s[i];
    if (t > t1_s) {
      break;
    }
    const float v = values[i];
    if (!std::isfinite(v)) {
      pending_gap = true;
      continue;
    }
    const auto index = std::min(static_cast<std::size_t>((t - t0_s) * per_second), nc - 1);
    ColumnRange& c = columns[index];
    if (c.empty()) {
      c.first = v;
      c.gap_before = pending_gap;
    }
    // A gap inside one column is narrower than a pixel: the column's bar covers it.
    pending_gap = false;
    c.min = std::min(c.min, v);
    c.max = std::max(c.max, v);
    c.last = v;
  }
}

std::size_t niceTicks(double lo, double hi, int target, std::span<double> out, double* step) {
  if (step != nullptr) {
    *step = 0.0;
  }
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || target < 1 || out.empty()) {
    return 0;
  }
  const double raw = (hi - lo) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double nice = magnitude;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    nice = m * magnitude;
    if (nice >= raw) {
      break;
    }
  }
  if (step != nullptr) {
    *step = nice;
  }
  std::size_t count = 0;
  for (double k = std::ceil(lo / nice - 1e-9); count < out.size(); k += 1.0) {
    const double v = k * nice;
    if (v > hi + nice * 1e-9) {
      break;
    }
    out[count++] = std::abs(v) < nice * 1e-9 ? 0.0 : v;  // No "-0".
  }
  return count;
}

PlotWidget::PlotWidget(std::size_t capacity, QWidget* parent)
    : QWidget(parent), capacity_(std::max<std::size_t>(capacity, 1)) {
  times_.assign(2 * capacity_, 0.0);
  // Every pixel is painted by paintEvent (background first): Qt need not clear it.
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  time_title_ = tr("time (s)");
  updateMargins();
}

PlotWidget::~PlotWidget() = default;

int PlotWidget::addSeries(const QString& name, const QColor& colour, Axis axis) {
  Series s;
  s.name = name;
  s.colour = colour;
  s.axis = axis;
  // Samples appended before this series existed have no value for it.
  s.values.assign(2 * capacity_, kNaN);
  series_.push_back(std::move(s));
  updateMargins();
  update();
  return static_cast<int>(series_.size()) - 1;
}

void PlotWidget::setSeriesVisible(int series, bool visible) {
  if (series < 0 || series >= seriesCount() || series_[series].visible == visible) {
    return;
  }
  series_[series].visible = visible;
  updateMargins();
  update();
}

bool PlotWidget::seriesVisible(int series) const {
  return series >= 0 && series < seriesCount() && series_[series].visible;
}

QColor PlotWidget::seriesColour(int series) const {
  return series >= 0 && series < seriesCount() ? series_[series].colour : QColor();
}

void PlotWidget::append(double t_s, std::span<const float> values) {
  if (count_ > 0 && t_s < newestTime()) {
    clear();
  }
  std::size_t p = 0;
  if (count_ < capacity_) {
    p = start_ + count_;
    if (p >= capacity_) {
      p -= capacity_;
    }
    ++count_;
  } else {
    // Full: the oldest sample's slot takes the new one.
    wrapped_ = true;
    p = start_;
    start_ = start_ + 1 == capacity_ ? 0 : start_ + 1;
  }
  times_[p] = t_s;
  times_[p + capacity_] = t_s;
  for (std::size_t i = 0; i < series_.size(); ++i) {
    const float v = i < values.size() ? values[i] : kNaN;
    series_[i].values[p] = v;
    series_[i].values[p + capacity_] = v;
  }
  update();
}

void PlotWidget::clear() {
  wrapped_ = false;
  start_ = 0;
  count_ = 0;
  update();
}

void PlotWidget::setWindow(double seconds) {
  if (seconds > 0.0 && std::isfinite(seconds)) {
    window_s_ = seconds;
    update();
  }
}

void PlotWidget::setYRange(double min, double max, Axis axis) {
  if (!(max > min)) {
    return;
  }
  AxisState& a = axisState(axis);
  a.min = min;
  a.max = max;
  a.autoscale = false;
  update();
}

void PlotWidget::setAutoY(bool on, Axis axis) {
  axisState(axis).autoscale = on;
  update();
}

void PlotWidget::setAutoYInclude(double min, double max, Axis axis) {
  AxisState& a = axisState(axis);
  a.include_min = min;
  a.include_max = max;
  update();
}

void PlotWidget::setAxis(Axis axis, const QString& title, double display_scale) {
  AxisState& a = axisState(axis);
  a.title = title;
  a.display_scale = display_scale;
  updateMargins();
  update();
}

void PlotWidget::setTimeAxisTitle(const QString& title) {
  time_title_ = title;
  updateMargins();
  update();
}

int PlotWidget::addBand(double y0, double y1, const QColor& colour, const QString& label,
                        Axis axis) {
  bands_.push_back(Band{std::min(y0, y1), std::max(y0, y1), colour, label, axis});
  update();
  return static_cast<int>(bands_.size()) - 1;
}

void PlotWidget::clearBands() {
  bands_.clear();
  update();
}

void PlotWidget::setThreshold(int id, double y, const QColor& colour, const QString& label,
                              Axis axis) {
  for (Threshold& t : thresholds_) {
    if (t.id == id) {
      if (t.y != y || t.colour != colour || t.label != label || t.axis != axis) {
        t.y = y;
        t.colour = colour;
        t.label = label;
        t.axis = axis;
        update();
      }
      return;
    }
  }
  thresholds_.push_back(Threshold{id, y, colour, label, axis});
  update();
}

void PlotWidget::removeThreshold(int id) {
  const auto it = std::remove_if(thresholds_.begin(), thresholds_.end(),
                                 [id](const Threshold& t) { return t.id == id; });
  if (it != thresholds_.end()) {
    thresholds_.erase(it, thresholds_.end());
    update();
  }
}

float PlotWidget::sampleValue(int series, std::size_t i) const {
  if (series < 0 || series >= seriesCount() || i >= count_) {
    return kNaN;
  }
  return series_[series].values[start_ + i];
}

double PlotWidget::newestTime() const {
  return count_ == 0 ? 0.0 : times_[start_ + count_ - 1];
}

QRect PlotWidget::plotArea() const {
  return QRect(margin_left_, margin_top_, std::max(1, width() - margin_left_ - margin_right_),
               std::max(1, height() - margin_top_ - margin_bottom_));
}

std::pair<double, double> PlotWidget::yRange(Axis axis) const {
  const AxisState& a = axisState(axis);
  return {a.min, a.max};
}

std::pair<double, double> PlotWidget::timeRange() const {
  if (count_ == 0) {
    return {0.0, window_s_};
  }
  const double newest = newestTime();
  // Until the first window is full the plot fills from the left (an oscilloscope's first
  // sweep) instead of showing times before the first sample; then it slides.
  const double oldest = times_[start_];
  if (!wrapped_ && newest - oldest < window_s_) {
    return {oldest, oldest + window_s_};
  }
  return {newest - window_s_, newest};
}

double PlotWidget::rowOfF(double y, const AxisState& axis, const QRect& area) const {
  const double span = axis.max - axis.min;
  const double row = area.top() + (axis.max - y) / span * (area.height() - 1);
  const double reach = static_cast<double>(kRowClampHeights) * area.height();
  return std::clamp(row, area.top() - reach, area.bottom() + reach);
}

int PlotWidget::rowOf(double y, Axis axis) const {
  return static_cast<int>(std::lround(rowOfF(y, axisState(axis), plotArea())));
}

int PlotWidget::columnOf(double t_s) const {
  const QRect area = plotArea();
  const auto [t0, t1] = timeRange();
  const double c = std::floor((t_s - t0) / (t1 - t0) * area.width());
  return area.left() + static_cast<int>(std::clamp(c, 0.0, area.width() - 1.0));
}

QSize PlotWidget::sizeHint() const {
  return {480, 220};
}

QSize PlotWidget::minimumSizeHint() const {
  return {200, 120};
}

bool PlotWidget::rightAxisUsed() const {
  return std::any_of(series_.begin(), series_.end(),
                     [](const Series& s) { return s.visible && s.axis == Axis::Right; });
}

std::size_t PlotWidget::firstAtOrAfter(double t_s) const {
  const auto begin = times_.begin() + static_cast<std::ptrdiff_t>(start_);
  const auto end = begin + static_cast<std::ptrdiff_t>(count_);
  return static_cast<std::size_t>(std::lower_bound(begin, end, t_s) - begin);
}

void PlotWidget::updateMargins() {
  const QFontMetrics fm = fontMetrics();
  const int label_width = fm.horizontalAdvance(QStringLiteral("-0000.0"));
  const int title_height = fm.height() + 2;
  margin_left_ = 4 + (left_.title.isEmpty() ? 0 : title_height) + label_width + kTickLength;
  margin_right_ = rightAxisUsed()
                      ? 4 + (right_.title.isEmpty() ? 0 : title_height) + label_width + kTickLength
                      : fm.horizontalAdvance(QStringLiteral("00")) / 2 + 4;
  // The legend sits above the plot, in rows as wide as the plot, so it never hides data or a
  // threshold; laid out here (on resize or a change of series), only drawn in paintEvent.
  legend_.clear();
  legend_box_ = QRect();
  constexpr int kGap = 12;
  const int line_height = fm.height();
  const int x0 = margin_left_, x_end = std::max(x0 + 1, width() - margin_right_);
  int x = x0, y = 2;
  for (std::size_t i = 0; i < series_.size(); ++i) {
    const int w = kLegendSwatch + 4 + fm.horizontalAdvance(series_[i].name);
    if (x + w > x_end && x > x0) {
      x = x0;
      y += line_height;
    }
    const QRect r(x, y, w, line_height);
    legend_.emplace_back(r, static_cast<int>(i));
    legend_box_ = legend_box_.united(r);
    x += w + kGap;
  }
  margin_top_ = legend_.empty() ? fm.height() / 2 + 2 : legend_box_.bottom() + 1 + fm.height() / 2;
  margin_bottom_ = kTickLength + fm.height() + (time_title_.isEmpty() ? 0 : title_height) + 2;
}

void PlotWidget::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  updateMargins();
}

void PlotWidget::changeEvent(QEvent* event) {
  if (event->type() == QEvent::FontChange || event->type() == QEvent::StyleChange) {
    updateMargins();
  }
  QWidget::changeEvent(event);
}

void PlotWidget::decimateVisible(int plot_width) {
  const auto [t0, t1] = timeRange();
  // Only the window is handed over: the scan starts at its first sample.
  const std::size_t i0 = firstAtOrAfter(t0);
  const std::size_t n = count_ - i0;
  const std::span<const double> times(times_.data() + start_ + i0, n);
  for (Series& s : series_) {
    if (!s.visible) {
      continue;
    }
    s.columns.resize(static_cast<std::size_t>(plot_width));  // Allocates only on a resize.
    decimateMinMax(times, std::span<const float>(s.values.data() + start_ + i0, n), t0, t1,
                   s.columns);
  }
}

void PlotWidget::updateAutoRanges() {
  for (const Axis axis : {Axis::Left, Axis::Right}) {
    AxisState& a = axisState(axis);
    if (!a.autoscale) {
      continue;
    }
    double lo = a.include_min, hi = a.include_max;
    for (const Series& s : series_) {
      if (!s.visible || s.axis != axis) {
        continue;
      }
      for (const ColumnRange& c : s.columns) {
        if (!c.empty()) {
          lo = std::min(lo, static_cast<double>(c.min));
          hi = std::max(hi, static_cast<double>(c.max));
        }
      }
    }
    // The thresholds in force are part of what the operator must see the data against.
    for (const Threshold& t : thresholds_) {
      if (t.axis == axis && std::isfinite(t.y)) {
        lo = std::min(lo, t.y);
        hi = std::max(hi, t.y);
      }
    }
    if (!(hi >= lo)) {
      lo = -1.0;
      hi = 1.0;
    }
    if (hi - lo < 1e-9) {
      const double pad = std::max(std::abs(hi) * 0.1, 1e-3);
      lo -= pad;
      hi += pad;
    }
    const double pad = (hi - lo) * 0.05;
    a.min = lo - pad;
    a.max = hi + pad;
  }
}

void PlotWidget::paintEvent(QPaintEvent* /*event*/) {
  // The frame is composed in an image of our own (allocated on a resize only) because the
  // curves are written into its pixels directly: a noisy 1 kHz series is a tall bar in every
  // column, and QPainter's cosmetic stroker spends a call per pixel on vertical lines.
  const qreal dpr = devicePixelRatioF();
  const QSize device_size(static_cast<int>(std::ceil(width() * dpr)),
                          static_cast<int>(std::ceil(height() * dpr)));
  if (frame_.size() != device_size || frame_.devicePixelRatio() != dpr) {
    frame_ = QImage(device_size, QImage::Format_RGB32);
    frame_.setDevicePixelRatio(dpr);
  }
  const QRect area = plotArea();
  const QRect device_area(static_cast<int>(std::lround(area.left() * dpr)),
                          static_cast<int>(std::lround(area.top() * dpr)),
                          std::max(1, static_cast<int>(std::lround(area.width() * dpr))),
                          std::max(1, static_cast<int>(std::lround(area.height() * dpr))));
  decimateVisible(device_area.width());
  updateAutoRanges();
  // The background, the bands and the grid are written into the pixels by hand too:
  // QPainter hands big fills to its thread pool (more wake-ups than work on a small machine)
  // and draws vertical lines a pixel per call.
  // The margins and the plot each once (no pixel filled twice).
  const QColor window_colour = palette().color(QPalette::Window);
  const QRect all = frame_.rect();
  paintRect(QRect(0, 0, all.width(), device_area.top()), window_colour);
  paintRect(QRect(0, device_area.bottom() + 1, all.width(), all.height()), window_colour);
  paintRect(QRect(0, device_area.top(), device_area.left(), device_area.height()), window_colour);
  paintRect(QRect(device_area.right() + 1, device_area.top(), all.width(), device_area.height()),
            window_colour);
  paintRect(device_area, palette().color(QPalette::Base));
  for (const Band& b : bands_) {
    paintRect(toDevice(bandRect(b, area)), b.colour);
  }
  drawGrid(device_area);
  if (std::any_of(bands_.begin(), bands_.end(), [](const Band& b) { return !b.label.isEmpty(); })) {
    QPainter painter(&frame_);
    drawBandLabels(painter, area);
  }
  for (const Series& s : series_) {
    if (s.visible) {
      rasteriseSeries(device_area, s);
    }
  }
  {
    QPainter painter(&frame_);
    drawThresholds(painter, area);
    drawAxes(painter, area);
    drawLegend(painter);
  }
  QPainter painter(this);
  painter.drawImage(0, 0, frame_);
}

QRect PlotWidget::toDevice(const QRect& logical) const {
  const qreal dpr = frame_.devicePixelRatio();
  return QRect(static_cast<int>(std::lround(logical.left() * dpr)),
               static_cast<int>(std::lround(logical.top() * dpr)),
               static_cast<int>(std::lround(logical.width() * dpr)),
               static_cast<int>(std::lround(logical.height() * dpr)));
}

void PlotWidget::paintRect(const QRect& device, const QColor& colour) {
  const QRect r = device.intersected(frame_.rect());
  const int alpha = colour.alpha();
  if (r.isEmpty() || alpha == 0) {
    return;
  }
  uchar* bits = frame_.bits();
  const qsizetype bpl = frame_.bytesPerLine();
  const QRgb c = colour.rgb();
  for (int y = r.top(); y <= r.bottom(); ++y) {
    QRgb* line = reinterpret_cast<QRgb*>(bits + y * bpl);
    if (alpha == 255) {
      std::fill(line + r.left(), line + r.right() + 1, c);
      continue;
    }
    for (int x = r.left(); x <= r.right(); ++x) {
      const QRgb p = line[x];
      const auto mix = [&](int src, int dst) { return (src * alpha + dst * (255 - alpha)) / 255; };
      line[x] = qRgb(mix(qRed(c), qRed(p)), mix(qGreen(c), qGreen(p)), mix(qBlue(c), qBlue(p)));
    }
  }
}

QRect PlotWidget::bandRect(const Band& band, const QRect& area) const {
  const AxisState& a = axisState(band.axis);
  const double top = std::max<double>(rowOfF(band.y1, a, area), area.top());
  const double bottom = std::min<double>(rowOfF(band.y0, a, area), area.bottom());
  if (bottom < top) {
    return {};
  }
  const int y_top = static_cast<int>(std::lround(top));
  const int y_bottom = static_cast<int>(std::lround(bottom));
  return QRect(area.left(), y_top, area.width(), y_bottom - y_top + 1);
}

void PlotWidget::drawBandLabels(QPainter& painter, const QRect& area) const {
  const int text_height = fontMetrics().height();
  for (const Band& b : bands_) {
    const QRect r = bandRect(b, area);
    if (!b.label.isEmpty() && r.height() > text_height) {
      painter.setPen(b.colour.darker(260));
      painter.drawText(QRect(r.left() + 4, r.top(), r.width() / 2, r.height()),
                       Qt::AlignLeft | Qt::AlignVCenter, b.label);
    }
  }
}

void PlotWidget::drawGrid(const QRect& device_area) {
  std::array<double, kMaxTicks> ticks{};
  QColor grid = palette().color(QPalette::Text);
  grid.setAlpha(28);
  const auto [t0, t1] = timeRange();
  const qreal dpr = frame_.devicePixelRatio();
  const int logical_width = static_cast<int>(device_area.width() / dpr);
  const int logical_height = static_cast<int>(device_area.height() / dpr);
  const std::size_t nx = niceTicks(t0, t1, std::max(2, logical_width / 80), ticks);
  for (std::size_t i = 0; i < nx; ++i) {
    const int x =
        device_area.left() + static_cast<int>((ticks[i] - t0) / (t1 - t0) * device_area.width());
    paintRect(QRect(x, device_area.top(), 1, device_area.height()), grid);
  }
  const double scale = left_.display_scale;
  const std::size_t ny =
      niceTicks(left_.min * scale, left_.max * scale, std::max(2, logical_height / 40), ticks);
  for (std::size_t i = 0; i < ny; ++i) {
    const int y = static_cast<int>(std::lround(rowOfF(ticks[i] / scale, left_, device_area)));
    paintRect(QRect(device_area.left(), y, device_area.width(), 1), grid);
  }
}

void PlotWidget::rasteriseSeries(const QRect& device_area, const Series& series) {
  const AxisState& a = axisState(series.axis);
  const QRgb colour = series.colour.rgb();
  const int top = device_area.top(), bottom = device_area.bottom();
  // rowOfF, inlined: this runs for four values of every column of every series.
  const double rows_per_unit = (device_area.height() - 1) / (a.max - a.min);
  const double base = device_area.top() + a.max * rows_per_unit;
  const double reach = static_cast<double>(kRowClampHeights) * device_area.height();
  const double row_min = top - reach, row_max = bottom + reach;
  const auto row = [&](double v) { return std::clamp(base - v * rows_per_unit, row_min, row_max); };
  QRgb* const pixels = reinterpret_cast<QRgb*>(frame_.bits());  // One detach check, not per run.
  const qsizetype stride = frame_.bytesPerLine() / static_cast<qsizetype>(sizeof(QRgb));
  // One vertical run of pixels in column x between rows r0 and r1 (either order), clipped.
  const auto span = [&](int x, double r0, double r1) {
    // Rounding by truncation of a positive number: rows are ≥ row_min > −kRoundOffset.
    int y0 = static_cast<int>(std::min(r0, r1) + 0.5 + kRoundOffset) - kRoundOffset;
    int y1 = static_cast<int>(std::max(r0, r1) + 0.5 + kRoundOffset) - kRoundOffset;
    if (y1 < top || y0 > bottom) {
      return;
    }
    y0 = std::max(y0, top);
    y1 = std::min(y1, bottom);
    QRgb* p = pixels + y0 * stride + x;
    for (int y = y0; y <= y1; ++y, p += stride) {
      *p = colour;
    }
  };
  // Each column is a bar from its min to its max, widened to reach the previous column's last
  // value: the same pixels as a 1-px polyline through first, min, max, last of every column.
  // Columns without samples between two that have some get the straight line between them.
  bool have_previous = false;
  int previous_x = 0;
  double previous_row = 0.0;
  for (std::size_t c = 0; c < series.columns.size(); ++c) {
    const ColumnRange& r = series.columns[c];
    if (r.empty()) {
      continue;
    }
    const int x = device_area.left() + static_cast<int>(c);
    const double first = row(r.first);
    double lo = row(r.max), hi = row(r.min);  // Rows grow downward.
    if (have_previous && !r.gap_before) {
      const int dx = x - previous_x;
      double entry = previous_row;
      for (int k = 1; k < dx; ++k) {
        const double next = previous_row + (first - previous_row) * k / dx;
        span(previous_x + k, entry, next);
        entry = next;
      }
      lo = std::min(lo, entry);
      hi = std::max(hi, entry);
    }
    span(x, lo, hi);
    have_previous = true;
    previous_x = x;
    previous_row = row(r.last);
  }
}

void PlotWidget::drawThresholds(QPainter& painter, const QRect& area) const {
  const QFontMetrics fm = fontMetrics();
  for (const Threshold& t : thresholds_) {
    const double y = rowOfF(t.y, axisState(t.axis), area);
    if (!std::isfinite(t.y) || y < area.top() || y > area.bottom()) {
      continue;
    }
    const int yi = static_cast<int>(std::lround(y));
    painter.setPen(QPen(t.colour, 0, Qt::DashLine));
    painter.drawLine(area.left(), yi, area.right(), yi);
    if (!t.label.isEmpty()) {
      painter.setPen(t.colour);
      const int w = fm.horizontalAdvance(t.label);
      const int text_y = yi - fm.descent() - 1 >= area.top() + fm.ascent() ? yi - fm.descent() - 1
                                                                           : yi + fm.ascent() + 1;
      painter.drawText(area.right() - w - 4, text_y, t.label);
    }
  }
}

void PlotWidget::drawAxes(QPainter& painter, const QRect& area) const {
  const QFontMetrics fm = fontMetrics();
  const QLocale locale = this->locale();
  const QColor text = palette().color(QPalette::WindowText);
  std::array<double, kMaxTicks> ticks{};
  double step = 0.0;
  painter.setPen(QPen(text, 0));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(area.adjusted(-1, -1, 0, 0));  // Just outside: the data keep every column.

  // Time axis.
  const auto [t0, t1] = timeRange();
  const std::size_t nx = niceTicks(t0, t1, std::max(2, area.width() / 80), ticks, &step);
  const int x_decimals = decimalsFor(step);
  for (std::size_t i = 0; i < nx; ++i) {
    const int x = area.left() + static_cast<int>((ticks[i] - t0) / (t1 - t0) * area.width());
    painter.drawLine(x, area.bottom() + 1, x, area.bottom() + kTickLength);
    const QString label = locale.toString(ticks[i], 'f', x_decimals);
    const int w = fm.horizontalAdvance(label);
    painter.drawText(x - w / 2, area.bottom() + kTickLength + fm.ascent() + 1, label);
  }
  if (!time_title_.isEmpty()) {
    painter.drawText(QRect(area.left(), height() - fm.height() - 2, area.width(), fm.height()),
                     Qt::AlignCenter, time_title_);
  }

  // Value axes: left always, right when a visible series uses it.
  for (const Axis axis : {Axis::Left, Axis::Right}) {
    if (axis == Axis::Right && !rightAxisUsed()) {
      continue;
    }
    const AxisState& a = axisState(axis);
    const bool left = axis == Axis::Left;
    const double scale = a.display_scale;
    const std::size_t ny =
        niceTicks(a.min * scale, a.max * scale, std::max(2, area.height() / 40), ticks, &step);
    const int decimals = decimalsFor(step);
    const int x_edge = left ? area.left() : area.right();
    for (std::size_t i = 0; i < ny; ++i) {
      const int y = static_cast<int>(std::lround(rowOfF(ticks[i] / scale, a, area)));
      // Ticks stay outside the plot: its edge columns hold the oldest and newest samples.
      painter.drawLine(left ? x_edge - 1 : x_edge + 1, y,
                       left ? x_edge - kTickLength : x_edge + kTickLength, y);
      const QString label = locale.toString(ticks[i], 'f', decimals);
      const int w = fm.horizontalAdvance(label);
      const int x = left ? x_edge - kTickLength - 2 - w : x_edge + kTickLength + 2;
      painter.drawText(x, y + fm.ascent() / 2 - 1, label);
    }
    if (!a.title.isEmpty()) {
      painter.save();
      const int x = left ? 2 : width() - 2;
      painter.translate(x, area.center().y());
      painter.rotate(left ? -90.0 : 90.0);
      painter.drawText(QRect(-area.height() / 2, 0, area.height(), fm.height()), Qt::AlignCenter,
                       a.title);
      painter.restore();
    }
  }
}

void PlotWidget::drawLegend(QPainter& painter) const {
  const QFontMetrics fm = fontMetrics();
  const QColor text = palette().color(QPalette::WindowText);
  QColor muted = text;
  muted.setAlpha(110);
  for (const auto& [r, i] : legend_) {
    const Series& s = series_[static_cast<std::size_t>(i)];
    const int mid = r.center().y();
    if (s.visible) {
      painter.fillRect(QRect(r.left(), mid - 1, kLegendSwatch, 3), s.colour);
    } else {
      painter.setPen(QPen(s.colour, 0, Qt::DotLine));
      painter.drawLine(r.left(), mid, r.left() + kLegendSwatch, mid);
    }
    painter.setPen(s.visible ? text : muted);
    painter.drawText(r.left() + kLegendSwatch + 4, r.top() + fm.ascent(), s.name);
  }
}

void PlotWidget::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    for (const auto& [r, i] : legend_) {
      if (r.contains(event->position().toPoint())) {
        const bool visible = !series_[i].visible;
        setSeriesVisible(i, visible);
        emit seriesVisibilityChanged(i, visible);
        event->accept();
        return;
      }
    }
  }
  QWidget::mousePressEvent(event);
}

}  // namespace handover::console
