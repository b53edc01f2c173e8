#pragma once
// A fast live time-series plot drawn with QPainter. Qt Charts redraws every point as a scene
// item; at 1 kHz × 6 series in a 10 s window that is 60 000 items per frame. Here each series
// is reduced to one min/max pair per pixel column (decimateMinMax) before anything is drawn,
// so a repaint costs O(visible samples) to scan plus O(width) to draw, whatever the rate.
// The frame is composed in an image of the widget's size: text, ticks and dashed thresholds
// by QPainter, the fills, the grid and the curves (one vertical run of pixels per column) by
// hand, because QPainter strokes a vertical line a pixel per call and hands large fills to a
// thread pool. Measured: 7 noisy 1 kHz series in a 10 s window, 1200×400, ≈ 1.5 ms a frame.
//
// Storage: one bounded ring per series, preallocated at construction (and at addSeries), kept
// as a mirrored buffer — every sample is written at i and i + capacity — so the newest
// `capacity` samples are always one contiguous span: the visible window is found by binary
// search on time and handed to the decimation as a plain span, with no wrap-around split.
// Appending in steady state allocates nothing.
//
// Values are stored in the caller's units (SI); an axis may show them scaled (m shown as mm)
// via setAxis(..., display_scale).

#include <QColor>
#include <QImage>
#include <QString>
#include <QWidget>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace handover::console {

/// One pixel column's reduction of a series.
struct ColumnRange {
  float min = std::numeric_limits<float>::infinity();
  float max = -std::numeric_limits<float>::infinity();
  float first = 0.0f;  ///< The column's first and last finite values (to join neighbours).
  float last = 0.0f;
  /// A NaN came between the previous finite sample (in an earlier column) and this column's
  /// first one: the line must not be joined across.
  bool gap_before = false;
  bool empty() const { return !(min <= max); }
};

/// Reduces the samples (t_s[i], values[i]) with t in [t0_s, t1_s] to one ColumnRange per
/// element of `columns`: column c holds t in [t0 + c·w, t0 + (c+1)·w), w = (t1 − t0) / size,
/// t1 itself falls in the last column. Every finite value lands in exactly one column, so a
/// single-sample spike survives as that column's max. NaN values are gaps. `t_s` must be
/// ascending and as long as `values`. `columns` is reset first. O(samples + columns).
void decimateMinMax(std::span<const double> t_s, std::span<const float> values, double t0_s,
                    double t1_s, std::span<ColumnRange> columns);

/// "Nice" tick values (1, 2, 5 × 10^k steps) inside [lo, hi], about `target` of them, written
/// to `out` (at most its size); returns how many, and the step through `step` when given.
std::size_t niceTicks(double lo, double hi, int target, std::span<double> out,
                      double* step = nullptr);

class PlotWidget : public QWidget {
  Q_OBJECT

 public:
  enum class Axis { Left, Right };

  /// `capacity`: samples kept per series (e.g. window × highest rate); preallocated here.
  explicit PlotWidget(std::size_t capacity, QWidget* parent = nullptr);
  ~PlotWidget() override;

  /// Adds a series; returns its index (the position of its value in append()).
  int addSeries(const QString& name, const QColor& colour, Axis axis = Axis::Left);
  int seriesCount() const { return static_cast<int>(series_.size()); }
  void setSeriesVisible(int series, bool visible);
  bool seriesVisible(int series) const;
  QColor seriesColour(int series) const;

  /// One sample: a time and one value per series, in addSeries order (missing ones are NaN,
  /// extra ones ignored). NaN makes a gap. Time must not go backwards: a clock that restarts
  /// (a new episode) starts the plot over.
  void append(double t_s, std::span<const float> values);
  void clear();

  /// The x axis shows [newest − window, newest] (until the first window is full, and nothing
  /// was dropped, [oldest, oldest + window]: the plot fills from the left, then slides).
  void setWindow(double seconds);
  double window() const { return window_s_; }

  void setYRange(double min, double max, Axis axis = Axis::Left);
  /// Auto range: fits the visible samples (and the thresholds and the included range below)
  /// at each repaint.
  void setAutoY(bool on, Axis axis = Axis::Left);
  /// A range auto mode always shows, even when the data are smaller (keeps bands readable).
  void setAutoYInclude(double min, double max, Axis axis = Axis::Left);
  /// Axis title ("error (mm)") and the factor from stored values to displayed tick values.
  void setAxis(Axis axis, const QString& title, double display_scale = 1.0);
  void setTimeAxisTitle(const QString& title);

  /// A horizontal band [y0, y1] (stored units; ±infinity reach the plot's edge) behind the data.
  int addBand(double y0, double y1, const QColor& colour, const QString& label = {},
              Axis axis = Axis::Left);
  void clearBands();
  /// A dashed horizontal line; the same id moves it (cheap, meant to be called every tick).
  void setThreshold(int id, double y, const QColor& colour, const QString& label,
                    Axis axis = Axis::Left);
  void removeThreshold(int id);

  // Read access (tests, and panes that want the newest values).
  std::size_t capacity() const { return capacity_; }
  std::size_t sampleCount() const { return count_; }
  /// Sample i, 0 = oldest kept.
  double sampleTime(std::size_t i) const { return times_[start_ + i]; }
  float sampleValue(int series, std::size_t i) const;
  double newestTime() const;

  /// The rectangle the data are drawn in, for the current size.
  QRect plotArea() const;
  /// The y range in effect (the one of the last repaint for an auto axis).
  std::pair<double, double> yRange(Axis axis = Axis::Left) const;
  /// The time shown at the left and right edges.
  std::pair<double, double> timeRange() const;
  /// Pixel row of value y (stored units) on `axis`, and column of time t, under the ranges in
  /// effect. Rows and columns index the widget's pixels (what grab() gives).
  int rowOf(double y, Axis axis = Axis::Left) const;
  int columnOf(double t_s) const;
  /// Where the legend is (above the plot area); a click on an entry toggles its series.
  QRect legendRect() const { return legend_box_; }

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  /// A click on the legend toggled a series.
  void seriesVisibilityChanged(int series, bool visible);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  struct Series {
    QString name;
    QColor colour;
    Axis axis = Axis::Left;
    bool visible = true;
    std::vector<float> values;         ///< Mirrored ring, 2 × capacity.
    std::vector<ColumnRange> columns;  ///< Scratch for the repaint, one per plot column.
  };
  struct AxisState {
    double min = -1.0, max = 1.0;  ///< Fixed range, or the one of the last repaint when auto.
    bool autoscale = false;
    double include_min = std::numeric_limits<double>::infinity();
    double include_max = -std::numeric_limits<double>::infinity();
    QString title;
    double display_scale = 1.0;
  };
  struct Band {
    double y0, y1;
    QColor colour;
    QString label;
    Axis axis;
  };
  struct Threshold {
    int id;
    double y;
    QColor colour;
    QString label;
    Axis axis;
  };

  AxisState& axisState(Axis axis) { return axis == Axis::Left ? left_ : right_; }
  const AxisState& axisState(Axis axis) const { return axis == Axis::Left ? left_ : right_; }
  bool rightAxisUsed() const;
  /// Index of the first kept sample with time ≥ t (count_ if none).
  std::size_t firstAtOrAfter(double t_s) const;
  void decimateVisible(int plot_width);
  void updateAutoRanges();
  void updateMargins();
  QRect toDevice(const QRect& logical) const;
  /// Fills (opaque) or blends (translucent) a rectangle of frame_'s pixels; no painter may be
  /// active on frame_.
  void paintRect(const QRect& device, const QColor& colour);
  QRect bandRect(const Band& band, const QRect& area) const;
  void drawBandLabels(QPainter& painter, const QRect& area) const;
  void drawGrid(const QRect& device_area);
  void rasteriseSeries(const QRect& device_area, const Series& series);
  void drawThresholds(QPainter& painter, const QRect& area) const;
  void drawAxes(QPainter& painter, const QRect& area) const;
  void drawLegend(QPainter& painter) const;
  double rowOfF(double y, const AxisState& axis, const QRect& area) const;

  std::size_t capacity_;
  std::vector<double> times_;  ///< Mirrored ring, 2 × capacity.
  std::size_t start_ = 0;      ///< Physical index of the oldest sample, in [0, capacity).
  std::size_t count_ = 0;
  bool wrapped_ = false;  ///< A sample was overwritten since the last clear().
  std::vector<Series> series_;
  double window_s_ = 10.0;
  AxisState left_, right_;
  QString time_title_;
  std::vector<Band> bands_;
  std::vector<Threshold> thresholds_;
  // Layout, recomputed on resize and font change (not in paintEvent).
  int margin_left_ = 0, margin_right_ = 0, margin_top_ = 0, margin_bottom_ = 0;
  QImage frame_;  ///< The repaint is composed here (device pixels), then blitted.
  std::vector<std::pair<QRect, int>> legend_;  ///< Legend entries and their series.
  QRect legend_box_;
};

}  // namespace handover::console
