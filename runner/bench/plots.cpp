#include "runner/bench/plots.h"

#include <QFontMetrics>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace handover::bench {

namespace {

// Margins in pixels around the plotting area: the left holds the y ticks, the bottom the
// labels (bar charts turn theirs, so long object names fit).
constexpr int kLeft = 70, kRight = 40, kTop = 40;
const QColor kBar(70, 110, 170);
const QColor kLimit(200, 30, 30);

void frame(QPainter& p, const QRect& area, const QString& title) {
  p.setPen(Qt::black);
  QFont bold = p.font();
  bold.setBold(true);
  p.save();
  p.setFont(bold);
  p.drawText(QRect(0, 0, p.device()->width(), kTop), Qt::AlignCenter, title);
  p.restore();
  p.drawLine(area.bottomLeft(), area.topLeft());
  p.drawLine(area.bottomLeft(), area.bottomRight());
}

/// Horizontal grid lines with their values at the left, `ticks` + 1 of them from 0 to top.
void yTicks(QPainter& p, const QRect& area, double top, int ticks, const QString& unit) {
  for (int i = 0; i <= ticks; ++i) {
    const double v = top * i / ticks;
    const int y = area.bottom() - static_cast<int>(std::lround(area.height() * double(i) / ticks));
    p.setPen(QColor(220, 220, 220));
    if (i > 0)
      p.drawLine(area.left() + 1, y, area.right(), y);
    p.setPen(Qt::black);
    p.drawText(QRect(0, y - 10, kLeft - 6, 20), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(v, 'g', 3) + unit);
  }
}

/// The smallest of 1, 1.5, 2, 2.5, 3, 4, 5, 6, 8 × 10^k at or above v: an axis end whose
/// quarter ticks read as round numbers.
double niceCeil(double v) {
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (double step : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0})
    if (step * decade >= v * (1.0 - 1e-12))
      return step * decade;
  return 10.0 * decade;
}

QImage canvas(int width, int height) {
  QImage image(width, height, QImage::Format_RGB32);
  image.fill(Qt::white);
  return image;
}

}  // namespace

QImage rateBarChart(const QString& title, const QStringList& labels,
                    const std::vector<std::optional<double>>& rates,
                    const std::vector<int>& counts) {
  const int n = static_cast<int>(labels.size());
  const auto label = [&](int i) {
    return labels[i] +
           (i < static_cast<int>(counts.size()) ? QString(" (n=%1)").arg(counts[i]) : QString());
  };
  // The labels are turned 60° down: the longest sets the bottom margin, and the last one
  // reaches right of its bar.
  const QFontMetrics metrics{QFont()};
  int longest = 0;
  for (int i = 0; i < n; ++i)
    longest = std::max(longest, metrics.horizontalAdvance(label(i)));
  const int bottom = std::clamp(static_cast<int>(longest * 0.87) + 30, 60, 400);
  const int label_right = std::clamp(longest / 2 + 10, kRight, 250);
  QImage image = canvas(std::max(480, kLeft + label_right + 48 * n), 270 + bottom);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  const QRect area(kLeft, kTop, image.width() - kLeft - label_right,
                   image.height() - kTop - bottom);
  yTicks(p, area, 100.0, 4, "%");
  frame(p, area, title);
  const double slot = n > 0 ? double(area.width()) / n : area.width();
  for (int i = 0; i < n; ++i) {
    const int x0 = area.left() + static_cast<int>(slot * i + slot * 0.15);
    const int w = std::max(2, static_cast<int>(slot * 0.7));
    const auto rate = i < static_cast<int>(rates.size()) ? rates[i] : std::nullopt;
    if (rate) {
      const int h = static_cast<int>(std::lround(area.height() * std::clamp(*rate, 0.0, 1.0)));
      p.fillRect(QRect(x0, area.bottom() - h, w, h), kBar);
      p.setPen(Qt::black);
      p.drawText(QRect(x0 - 10, area.bottom() - h - 18, w + 20, 16), Qt::AlignCenter,
                 QString::number(*rate * 100.0, 'f', 0));
    } else {
      p.setPen(Qt::gray);
      p.drawText(QRect(x0 - 10, area.bottom() - 18, w + 20, 16), Qt::AlignCenter, "n/a");
    }
    // The label turned 60° down the left, the count under it.
    p.save();
    p.setPen(Qt::black);
    p.translate(x0 + w / 2.0, area.bottom() + 8);
    p.rotate(60);
    const QString count =
        i < static_cast<int>(counts.size()) ? QString(" (n=%1)").arg(counts[i]) : QString();
    p.drawText(QPoint(0, 0), labels[i] + count);
    p.restore();
  }
  return image;
}

QImage histogram(const QString& title, const QString& x_label, const std::vector<double>& values,
                 std::optional<double> limit, const QString& limit_label) {
  constexpr int kBottom = 60;
  QImage image = canvas(640, 360);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  const QRect area(kLeft, kTop, image.width() - kLeft - kRight, image.height() - kTop - kBottom);
  double top_x = values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
  if (limit)
    top_x = std::max(top_x, *limit * 1.1);
  top_x = top_x > 0.0 ? niceCeil(top_x) : 1.0;
  // √n bins (at least 5, at most 30): enough to show a shape, few enough to fill them.
  const int bins = std::clamp(static_cast<int>(std::ceil(std::sqrt(double(values.size())))), 5, 30);
  std::vector<int> counts(static_cast<std::size_t>(bins), 0);
  for (double v : values) {
    const int b = std::clamp(static_cast<int>(v / top_x * bins), 0, bins - 1);
    ++counts[static_cast<std::size_t>(b)];
  }
  const int most = std::max(1, *std::max_element(counts.begin(), counts.end()));
  yTicks(p, area, most, std::min(most, 5), QString());
  frame(p, area, title);
  const double bin_px = double(area.width()) / bins;
  for (int b = 0; b < bins; ++b) {
    const int h = static_cast<int>(std::lround(area.height() * double(counts[b]) / most));
    const int x0 = area.left() + static_cast<int>(std::lround(bin_px * b));
    const int x1 = area.left() + static_cast<int>(std::lround(bin_px * (b + 1)));
    p.fillRect(QRect(x0 + 1, area.bottom() - h, std::max(1, x1 - x0 - 1), h), kBar);
  }
  // x ticks at 0, ¼, ½, ¾ and the whole range.
  p.setPen(Qt::black);
  for (int i = 0; i <= 4; ++i) {
    const int x = area.left() + area.width() * i / 4;
    p.drawLine(x, area.bottom(), x, area.bottom() + 4);
    p.drawText(QRect(x - 40, area.bottom() + 6, 80, 16), Qt::AlignCenter,
               QString::number(top_x * i / 4, 'g', 3));
  }
  p.drawText(QRect(area.left(), area.bottom() + 26, area.width(), 20), Qt::AlignCenter,
             x_label + QString("   (n = %1)").arg(values.size()));
  if (limit) {
    const int x = area.left() + static_cast<int>(std::lround(area.width() * *limit / top_x));
    p.setPen(QPen(kLimit, 2, Qt::DashLine));
    p.drawLine(x, area.top(), x, area.bottom());
    // Right of the line when it fits, else left of it.
    const int w = p.fontMetrics().horizontalAdvance(limit_label) + 2;
    const bool right = x + 4 + w <= image.width();
    p.drawText(QRect(right ? x + 4 : x - 4 - w, area.top(), w, 16),
               right ? Qt::AlignLeft : Qt::AlignRight, limit_label);
  }
  if (values.empty()) {
    p.setPen(Qt::gray);
    p.drawText(area, Qt::AlignCenter, "no episodes measured this");
  }
  return image;
}

}  // namespace handover::bench
