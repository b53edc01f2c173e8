// The console's live plots: min/max decimation keeps every column's extremes (a one-sample
// spike included); a PlotWidget draws a series at the row of its value, slides its window,
// breaks its line at NaN, keeps only the newest samples of its ring and empties on clear();
// TrackingErrorPlot lays 000 Fig. 9's zone bands at the engine's zone bounds and leaves a gap
// where no target was seen; ForcePlot shows torques on demand and moves SF_force's line with
// the newest limit. Everything is checked on the pixels of a grab()bed widget.
#include <QImage>
#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/control/step_zones.h"
#include "gui/widgets/force_plot.h"
#include "gui/widgets/plot_widget.h"
#include "gui/widgets/tracking_error_plot.h"

using namespace handover;
using namespace handover::console;
using Axis = PlotWidget::Axis;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
const QColor kRed(255, 0, 0);

QImage grabImage(QWidget& w) {
  QImage image = w.grab().toImage().convertToFormat(QImage::Format_RGB32);
  // PLOTS_SAVE=dir keeps every grab, for a look by eye.
  if (qEnvironmentVariableIsSet("PLOTS_SAVE")) {
    static int serial = 0;
    image.save(QStringLiteral("%1/%2_%3.png")
                   .arg(qEnvironmentVariable("PLOTS_SAVE"),
                        QString::fromLatin1(QTest::currentTestFunction()))
                   .arg(serial++));
  }
  return image;
}

/// Pixels of exactly `colour` in `region`, outside `exclude`.
int countColour(const QImage& image, const QColor& colour, const QRect& region,
                const QRect& exclude = {}) {
  int n = 0;
  const QRect r = region.intersected(image.rect());
  for (int y = r.top(); y <= r.bottom(); ++y) {
    for (int x = r.left(); x <= r.right(); ++x) {
      if (!exclude.contains(x, y) && image.pixelColor(x, y).rgb() == colour.rgb()) {
        ++n;
      }
    }
  }
  return n;
}

/// Rows of column x that hold exactly `colour`.
std::vector<int> rowsOf(const QImage& image, int x, const QColor& colour) {
  std::vector<int> rows;
  for (int y = 0; y < image.height(); ++y) {
    if (image.pixelColor(x, y).rgb() == colour.rgb()) {
      rows.push_back(y);
    }
  }
  return rows;
}

bool hasRowNear(const std::vector<int>& rows, int row, int tolerance = 1) {
  for (const int r : rows) {
    if (std::abs(r - row) <= tolerance) {
      return true;
    }
  }
  return false;
}

/// Whether `colour` is at (x, y) or one of its horizontal neighbours (a grid line is 1 px).
bool colourNear(const QImage& image, int x, int y, const QColor& colour) {
  for (int dx = -1; dx <= 1; ++dx) {
    if (image.pixelColor(x + dx, y).rgb() == colour.rgb()) {
      return true;
    }
  }
  return false;
}

/// A plot with one red series on a fixed ±1 axis, sized and shown offscreen.
struct OneSeriesPlot {
  explicit OneSeriesPlot(std::size_t capacity = 20000) : plot(capacity) {
    plot.addSeries(QStringLiteral("s"), kRed);
    plot.setYRange(-1.0, 1.0);
    plot.resize(600, 300);
    plot.show();
  }
  void feed(double t0, double t1, double dt, float value) {
    for (double t = t0; t < t1 - 1e-9; t += dt) {
      const float v[] = {value};
      plot.append(t, v);
    }
  }
  PlotWidget plot;
};

}  // namespace

class TestConsolePlots : public QObject {
  Q_OBJECT

 private slots:
  void decimationKeepsExactColumnExtremes() {
    // 1000 samples over 1 s into 100 columns of 10 ms, with one spike at sample 537.
    std::vector<double> t(1000);
    std::vector<float> v(1000);
    for (std::size_t i = 0; i < t.size(); ++i) {
      t[i] = 0.001 * static_cast<double>(i) + 0.0005;
      v[i] = static_cast<float>(std::sin(0.031 * static_cast<double>(i)));
    }
    v[537] = 50.0f;
    std::vector<ColumnRange> columns(100);
    decimateMinMax(t, v, 0.0, 1.0, columns);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      float lo = std::numeric_limits<float>::infinity(), hi = -lo;
      for (std::size_t i = 10 * c; i < 10 * c + 10; ++i) {
        lo = std::min(lo, v[i]);
        hi = std::max(hi, v[i]);
      }
      QCOMPARE(columns[c].min, lo);
      QCOMPARE(columns[c].max, hi);
      QCOMPARE(columns[c].first, v[10 * c]);
      QCOMPARE(columns[c].last, v[10 * c + 9]);
      QVERIFY(!columns[c].gap_before);
    }
    QCOMPARE(columns[53].max, 50.0f);  // The spike survives.
    QVERIFY(columns[52].max < 2.0f && columns[54].max < 2.0f);

    // Outside [t0, t1] nothing lands; inside, the newest sample falls in the last column.
    decimateMinMax(t, v, 0.2, 0.3, columns);
    QCOMPARE(columns.back().last, v[299]);
    QCOMPARE(columns.front().first, v[200]);

    // NaN is a gap: the column after it is marked, and a column of NaN only stays empty.
    for (std::size_t i = 400; i < 420; ++i) {
      v[i] = kNaN;
    }
    decimateMinMax(t, v, 0.0, 1.0, columns);
    QVERIFY(columns[40].empty());
    QVERIFY(columns[41].empty());
    QVERIFY(columns[42].gap_before);
    QVERIFY(!columns[43].gap_before);
  }

  void constantSeriesIsDrawnAtItsRow() {
    OneSeriesPlot p;
    p.feed(0.0, 10.0, 0.01, 0.5f);
    QImage image = grabImage(p.plot);
    const QRect area = p.plot.plotArea();
    const int row = p.plot.rowOf(0.5);
    QVERIFY(row > area.top() + area.height() / 8 && row < area.center().y());
    for (const double t : {2.0, 5.0, 8.0}) {
      const std::vector<int> rows = rowsOf(image, p.plot.columnOf(t), kRed);
      QVERIFY2(!rows.empty(), "no series pixel in the column");
      for (const int r : rows) {
        QVERIFY2(std::abs(r - row) <= 1,
                 qPrintable(QString("red at row %1, want %2").arg(r).arg(row)));
      }
    }
    // Hidden, it is not drawn (the legend's own swatch aside).
    p.plot.setSeriesVisible(0, false);
    image = grabImage(p.plot);
    QCOMPARE(countColour(image, kRed, area, p.plot.legendRect()), 0);
  }

  void singleSpikeSurvivesOnScreen() {
    OneSeriesPlot p;
    for (int i = 0; i < 10000; ++i) {
      const float v[] = {i == 6123 ? 0.9f : 0.0f};
      p.plot.append(0.001 * i, v);
    }
    const QImage image = grabImage(p.plot);
    const std::vector<int> rows = rowsOf(image, p.plot.columnOf(6.123), kRed);
    QVERIFY(hasRowNear(rows, p.plot.rowOf(0.9)));
    QVERIFY(hasRowNear(rows, p.plot.rowOf(0.0)));
  }

  void windowSlides() {
    OneSeriesPlot p;
    p.plot.setWindow(10.0);
    p.feed(0.0, 5.0, 0.01, 0.5f);
    p.feed(5.0, 20.001, 0.01, -0.5f);
    const QImage image = grabImage(p.plot);
    const QRect area = p.plot.plotArea();
    const auto [t0, t1] = p.plot.timeRange();
    QCOMPARE(t1, p.plot.newestTime());
    QVERIFY(std::abs(t0 - (t1 - 10.0)) < 1e-9);
    // The +0.5 samples (t < 5 s) are older than the window: no red on their row anywhere.
    const int old_row = p.plot.rowOf(0.5);
    QCOMPARE(countColour(image, kRed, QRect(area.left(), old_row - 2, area.width(), 5),
                         p.plot.legendRect()),
             0);
    // The newest sample is at the right edge; the oldest visible one at the left edge.
    QVERIFY(hasRowNear(rowsOf(image, area.right(), kRed), p.plot.rowOf(-0.5)));
    QVERIFY(hasRowNear(rowsOf(image, area.left(), kRed), p.plot.rowOf(-0.5)));
    QCOMPARE(p.plot.columnOf(t1), area.right());
  }

  void nanMakesAGap() {
    OneSeriesPlot p;
    for (int i = 0; i <= 1000; ++i) {
      const double t = 0.01 * i;
      const float v[] = {t > 4.0 && t < 6.0 ? kNaN : 0.25f};
      p.plot.append(t, v);
    }
    const QImage image = grabImage(p.plot);
    const int row = p.plot.rowOf(0.25);
    QVERIFY(hasRowNear(rowsOf(image, p.plot.columnOf(2.0), kRed), row));
    QVERIFY(hasRowNear(rowsOf(image, p.plot.columnOf(8.0), kRed), row));
    for (const double t : {4.3, 5.0, 5.7}) {
      QVERIFY2(rowsOf(image, p.plot.columnOf(t), kRed).empty(), "the gap is bridged");
    }
  }

  void ringKeepsOnlyTheNewest() {
    PlotWidget plot(10000);
    plot.addSeries(QStringLiteral("s"), kRed);
    plot.addSeries(QStringLiteral("u"), Qt::blue);
    for (int i = 0; i < 20000; ++i) {
      const float v[] = {static_cast<float>(i), static_cast<float>(-i)};
      plot.append(0.001 * i, v);
    }
    QCOMPARE(plot.sampleCount(), std::size_t{10000});
    QCOMPARE(plot.capacity(), std::size_t{10000});
    for (std::size_t i = 0; i < plot.sampleCount(); ++i) {
      QCOMPARE(plot.sampleValue(0, i), static_cast<float>(10000 + i));
      QCOMPARE(plot.sampleValue(1, i), -static_cast<float>(10000 + i));
      QCOMPARE(plot.sampleTime(i), 0.001 * static_cast<double>(10000 + i));
    }
    QCOMPARE(plot.newestTime(), 0.001 * 19999);
    // A series added later has no values for the samples before it.
    plot.addSeries(QStringLiteral("late"), Qt::green);
    QVERIFY(std::isnan(plot.sampleValue(2, 0)));
  }

  void clearEmpties() {
    OneSeriesPlot p;
    p.feed(0.0, 10.0, 0.01, 0.5f);
    QVERIFY(countColour(grabImage(p.plot), kRed, p.plot.plotArea(), p.plot.legendRect()) > 0);
    p.plot.clear();
    QCOMPARE(p.plot.sampleCount(), std::size_t{0});
    QCOMPARE(countColour(grabImage(p.plot), kRed, p.plot.plotArea(), p.plot.legendRect()), 0);
    // A clock that restarts (a new episode without clear()) starts over as well.
    p.feed(0.0, 5.0, 0.01, 0.5f);
    p.feed(1.0, 2.0, 0.01, 0.5f);
    QCOMPARE(p.plot.sampleCount(), std::size_t{100});
  }

  void trackingErrorPlotDrawsZoneBands() {
    TrackingErrorPlot plot;
    plot.resize(700, 360);
    plot.show();
    QCOMPARE(plot.window(), TrackingErrorPlot::kDefaultWindowS);
    // The robot arrived: error 0, zone 0 (the curve is on the 0 row, away from the bounds).
    std::vector<PlotSample> samples;
    for (int i = 0; i < 300; ++i) {
      PlotSample s;
      s.t_s = i / 30.0;
      s.zone = 0;
      samples.push_back(s);
    }
    plot.appendSamples(samples);
    const QImage image = grabImage(plot);
    const control::StepZoneSettings zones;
    const double bound0 = zones.zones[0].max_error_m;  // 20 mm, 000 §3C.
    const double bound1 = zones.zones[1].max_error_m;
    const QRect area = plot.plotArea();
    const int x = area.left() + area.width() * 3 / 4;
    for (const double sign : {1.0, -1.0}) {
      const int row = plot.rowOf(sign * bound0);
      QVERIFY(std::abs(row - plot.rowOf(0.0)) > 8);  // Enough pixels to tell the sides apart.
      const int inside = row + (sign > 0 ? 3 : -3), outside = row - (sign > 0 ? 3 : -3);
      QVERIFY2(
          colourNear(image, x, inside, TrackingErrorPlot::zoneColour(0)),
          qPrintable(QString("row %1: %2").arg(inside).arg(image.pixelColor(x, inside).name())));
      QVERIFY2(
          colourNear(image, x, outside, TrackingErrorPlot::zoneColour(1)),
          qPrintable(QString("row %1: %2").arg(outside).arg(image.pixelColor(x, outside).name())));
      // Zone 2 lies beyond zone 1's bound.
      QVERIFY(colourNear(image, x, plot.rowOf(sign * (bound1 + 0.02)),
                         TrackingErrorPlot::zoneColour(2)));
    }
    // The error curves sit on the 0 row (err y is drawn last, over err x).
    const QColor ey = plot.seriesColour(TrackingErrorPlot::kErrorY);
    QVERIFY(hasRowNear(rowsOf(image, plot.columnOf(5.0), ey), plot.rowOf(0.0)));
  }

  void trackingErrorWithoutTargetIsAGap() {
    TrackingErrorPlot plot;
    plot.resize(700, 360);
    plot.show();
    std::vector<PlotSample> samples;
    for (int i = 0; i < 600; ++i) {
      PlotSample s;
      s.t_s = i / 30.0;
      const bool seen = s.t_s < 8.0 || s.t_s > 12.0;
      s.zone = seen ? 1 : -1;
      s.err_x_m = 0.04f;
      s.err_y_m = -0.04f;
      s.tcp_speed_mps = 0.09f;
      samples.push_back(s);
    }
    plot.appendSamples(samples);
    QVERIFY(std::isnan(plot.sampleValue(TrackingErrorPlot::kErrorX, 300)));  // t = 10 s.
    QCOMPARE(plot.sampleValue(TrackingErrorPlot::kTcpSpeed, 300), 0.09f);
    const QImage image = grabImage(plot);
    const QColor ex = plot.seriesColour(TrackingErrorPlot::kErrorX);
    const QColor ey = plot.seriesColour(TrackingErrorPlot::kErrorY);
    const QColor speed = plot.seriesColour(TrackingErrorPlot::kTcpSpeed);
    QVERIFY(hasRowNear(rowsOf(image, plot.columnOf(4.0), ex), plot.rowOf(0.04)));
    QVERIFY(hasRowNear(rowsOf(image, plot.columnOf(4.0), ey), plot.rowOf(-0.04)));
    QVERIFY(rowsOf(image, plot.columnOf(10.0), ex).empty());
    QVERIFY(rowsOf(image, plot.columnOf(10.0), ey).empty());
    // The robot's speed is drawn through the gap, on the right axis.
    QVERIFY(hasRowNear(rowsOf(image, plot.columnOf(10.0), speed), plot.rowOf(0.09, Axis::Right)));
  }

  void forcePlotTogglesTorques() {
    ForcePlot plot;
    plot.resize(700, 360);
    plot.show();
    QCOMPARE(plot.window(), ForcePlot::kDefaultWindowS);
    QVERIFY(!plot.showTorques());
    std::vector<PlotSample> samples;
    for (int i = 0; i < 5000; ++i) {
      PlotSample s;
      s.t_s = 0.001 * i;
      s.wrench = {1.0f, -2.0f, 3.0f, 0.3f, -0.2f, 0.1f};
      s.force_limit_n = 25.0f;
      samples.push_back(s);
    }
    plot.appendSamples(samples);
    const QColor tx = plot.seriesColour(ForcePlot::kTx);
    const QColor fz = plot.seriesColour(ForcePlot::kFz);
    QImage image = grabImage(plot);
    const int x = plot.columnOf(3.0);
    QVERIFY(hasRowNear(rowsOf(image, x, fz), plot.rowOf(3.0)));
    QCOMPARE(countColour(image, tx, plot.plotArea(), plot.legendRect()), 0);

    QSignalSpy spy(&plot, &ForcePlot::showTorquesChanged);
    plot.setShowTorques(true);
    QCOMPARE(spy.count(), 1);
    QVERIFY(plot.showTorques());
    image = grabImage(plot);
    QVERIFY(hasRowNear(rowsOf(image, x, tx), plot.rowOf(0.3, Axis::Right)));
    QVERIFY(plot.seriesVisible(ForcePlot::kTz));

    plot.setShowTorques(false);
    QCOMPARE(spy.count(), 2);
    image = grabImage(plot);
    QCOMPARE(countColour(image, tx, plot.plotArea(), plot.legendRect()), 0);
  }

  void legendClickTogglesASeries() {
    ForcePlot plot;
    plot.resize(700, 360);
    plot.show();
    const QRect legend = plot.legendRect();
    QVERIFY(!legend.isEmpty());
    QVERIFY(!legend.intersects(plot.plotArea()));  // The legend never hides data.
    QSignalSpy visibility(&plot, &PlotWidget::seriesVisibilityChanged);
    // The first entry is Fx.
    QTest::mouseClick(&plot, Qt::LeftButton, {}, QPoint(legend.left() + 4, legend.center().y()));
    QCOMPARE(visibility.count(), 1);
    QCOMPARE(visibility.at(0).at(0).toInt(), static_cast<int>(ForcePlot::kFx));
    QVERIFY(!plot.seriesVisible(ForcePlot::kFx));
    QTest::mouseClick(&plot, Qt::LeftButton, {}, QPoint(legend.left() + 4, legend.center().y()));
    QVERIFY(plot.seriesVisible(ForcePlot::kFx));
    // A click on the plot itself toggles nothing.
    QTest::mouseClick(&plot, Qt::LeftButton, {}, plot.plotArea().center());
    QCOMPARE(visibility.count(), 2);
  }

  void forcePlotMovesTheLimitLine() {
    ForcePlot plot;
    plot.resize(700, 360);
    plot.show();
    std::vector<PlotSample> samples(100);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      samples[i].t_s = 0.01 * static_cast<double>(i);
      samples[i].force_limit_n = 25.0f;
    }
    plot.appendSamples(samples);
    const QColor limit_colour(0xc0, 0x10, 0x10);
    const QColor trigger_colour(0x10, 0x80, 0x30);
    const QRect area = plot.plotArea();
    const auto dashed_on = [&](const QImage& image, int row, const QColor& colour) {
      return countColour(image, colour, QRect(area.left(), row, area.width() / 2, 1)) > 20;
    };
    QImage image = grabImage(plot);
    QVERIFY(dashed_on(image, plot.rowOf(25.0), limit_colour));
    QVERIFY(dashed_on(image, plot.rowOf(-25.0), limit_colour));
    QVERIFY(dashed_on(image, plot.rowOf(5.0), trigger_colour));  // 003 §IV-C, fixed.
    const int row_25_before = plot.rowOf(25.0);

    // The motion changes (a contact phase): the newest sample's limit moves the lines.
    for (auto& s : samples) {
      s.t_s += 1.0;
      s.force_limit_n = 60.0f;
    }
    plot.appendSamples(samples);
    image = grabImage(plot);
    QVERIFY(dashed_on(image, plot.rowOf(60.0), limit_colour));
    QVERIFY(dashed_on(image, plot.rowOf(-60.0), limit_colour));
    QVERIFY(!dashed_on(image, plot.rowOf(25.0), limit_colour));
    QVERIFY(plot.rowOf(25.0) != row_25_before);  // The auto range grew to show the new limit.
    QVERIFY(dashed_on(image, plot.rowOf(5.0), trigger_colour));
  }

  void clearEmptiesTheDerivedPlots() {
    ForcePlot force;
    TrackingErrorPlot error;
    std::vector<PlotSample> samples(50);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      samples[i].t_s = 0.01 * static_cast<double>(i);
      samples[i].zone = 0;
    }
    force.appendSamples(samples);
    error.appendSamples(samples);
    QCOMPARE(force.sampleCount(), samples.size());
    QCOMPARE(error.sampleCount(), samples.size());
    force.clear();
    error.clear();
    QCOMPARE(force.sampleCount(), std::size_t{0});
    QCOMPARE(error.sampleCount(), std::size_t{0});
  }

  void niceTicksAreRound() {
    std::array<double, 32> ticks{};
    double step = 0.0;
    const std::size_t n = niceTicks(-0.21, 0.21, 5, ticks, &step);
    QCOMPARE(step, 0.1);
    QCOMPARE(n, std::size_t{5});
    QCOMPARE(ticks[0], -0.2);
    QCOMPARE(ticks[2], 0.0);
    QCOMPARE(ticks[4], 0.2);
  }
};

QTEST_MAIN(TestConsolePlots)
#include "test_console_plots.moc"
