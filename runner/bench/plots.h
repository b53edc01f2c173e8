#pragma once
// The report's charts, drawn with QPainter on a QImage (no display, no chart library): a bar
// chart of rates and a histogram with an optional limit line. Needs a QGuiApplication (fonts);
// the offscreen platform will do.

#include <QImage>
#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

namespace handover::bench {

/// One bar per label, heights in 0 … 1 (shown as %); a missing value (nothing to rate) is
/// drawn as "n/a" with no bar. `counts` are printed under each label (n = …).
QImage rateBarChart(const QString& title, const QStringList& labels,
                    const std::vector<std::optional<double>>& rates,
                    const std::vector<int>& counts);

/// Histogram of `values` from 0 to their maximum (or the limit, whichever is larger); `limit`
/// draws a red vertical line labelled with `limit_label`.
QImage histogram(const QString& title, const QString& x_label, const std::vector<double>& values,
                 std::optional<double> limit = std::nullopt, const QString& limit_label = {});

}  // namespace handover::bench
