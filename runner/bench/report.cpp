#include "runner/bench/report.h"

#include <QDir>
#include <QJsonArray>
#include <QSaveFile>
#include <stdexcept>

#include "runner/bench/plots.h"
#include "runner/bench/summary.h"

namespace handover::bench {

namespace {

QString percent(const QJsonValue& rate) {
  return rate.isDouble() ? QString::number(rate.toDouble() * 100.0, 'f', 1) + " %"
                         : QStringLiteral("–");
}

/// A value in its SI unit, or "–" when there is none.
QString quantity(const QJsonValue& v, const QString& unit, int decimals) {
  return v.isDouble() ? QString::number(v.toDouble(), 'f', decimals) + " " + unit
                      : QStringLiteral("–");
}

QString row(const QStringList& cells) {
  return "| " + cells.join(" | ") + " |\n";
}

QString header(const QStringList& cells) {
  QStringList rule;
  for (qsizetype i = 0; i < cells.size(); ++i)
    rule << "---";
  return row(cells) + row(rule);
}

QString factorPlot(const QString& factor) {
  return "plots/factor_" + factor + ".png";
}
const QString kErrorPlot = QStringLiteral("plots/final_error.png");
const QString kForcePlot = QStringLiteral("plots/person_force.png");

QString overallSection(const QJsonObject& s) {
  const QJsonObject c = s.value("counts").toObject();
  QString md = "## Overall\n\n" + header({"", ""});
  md += row({"episodes", QString::number(c.value("episodes").toInt())});
  md += row({"ended as expected", QString("%1 (%2)")
                                      .arg(c.value("as_expected").toInt())
                                      .arg(percent(s.value("as_expected_rate")))});
  md += row({"success where success is expected",
             QString("%1 of %2 (%3)")
                 .arg(c.value("success_where_expected").toInt())
                 .arg(c.value("success_expected").toInt())
                 .arg(percent(s.value("success_where_expected_rate")))});
  md += row({"crashed", QString::number(c.value("crashed").toInt())});
  return md + "\n";
}

QString factorSection(const QJsonObject& s) {
  QString md = "## Per factor\n\n";
  const QJsonObject per = s.value("per_factor").toObject();
  for (const QString& factor : factorOrder(per)) {
    md += "### " + factor + "\n\n" +
          header({"value", "n", "as expected", "success where expected (n)"});
    for (const QJsonValue& v : per.value(factor).toArray()) {
      const QJsonObject o = v.toObject();
      md += row({o.value("value").toString(), QString::number(o.value("n").toInt()),
                 percent(o.value("as_expected_rate")),
                 QString("%1 (%2)")
                     .arg(percent(o.value("success_where_expected_rate")))
                     .arg(o.value("success_expected").toInt())});
    }
    md += "\n![success rate where expected, by " + factor + "](" + factorPlot(factor) + ")\n\n";
  }
  return md;
}

QString failureSection(const QJsonObject& s) {
  const QJsonObject modes = s.value("failure_modes").toObject();
  QString md = "## Failure modes\n\n";
  const QJsonObject counts = modes.value("counts").toObject();
  if (counts.isEmpty()) {
    md += "No episode failed.\n\n";
  } else {
    md += header({"failure", "episodes"});
    for (auto it = counts.begin(); it != counts.end(); ++it)
      md += row({it.key(), QString::number(it.value().toInt())});
    md += "\n";
  }
  const QJsonArray mismatches = modes.value("mismatches").toArray();
  if (mismatches.isEmpty())
    return md + "Every episode ended as expected.\n\n";
  md += "Not as expected:\n\n" + header({"scenario", "expected", "got"});
  for (const QJsonValue& m : mismatches)
    md += row({m["scenario"].toString(), m["expected"].toString(), m["got"].toString()});
  return md + "\n";
}

QString errorSection(const QJsonObject& s) {
  const QJsonObject e = s.value("final_error_m").toObject();
  return "## Final grasp error\n\nAt the last close of the gripper, the distance from the "
         "pads' centre to where a centred grip goes, in truth (episodes that closed).\n\n" +
         header({"n", "median", "p95", "max"}) +
         row({QString::number(e.value("n").toInt()), quantity(e.value("median"), "m", 4),
              quantity(e.value("p95"), "m", 4), quantity(e.value("max"), "m", 4)}) +
         "\n![final grasp error](" + kErrorPlot + ")\n\n";
}

QString phaseSection(const QJsonObject& s) {
  QString md =
      "## Phase durations\n\nTime an episode spends in each phase (retries added up).\n\n" +
      header({"phase", "n", "median", "p95"});
  for (const QJsonValue& v : s.value("phase_durations_s").toArray()) {
    const QJsonObject o = v.toObject();
    md += row({o.value("phase").toString(), QString::number(o.value("n").toInt()),
               quantity(o.value("median"), "s", 2), quantity(o.value("p95"), "s", 2)});
  }
  return md + "\n";
}

QString forceSection(const QJsonObject& s) {
  const QJsonObject f = s.value("person_force_n").toObject();
  const QString limit = quantity(f.value("limit_n"), "N", 0);
  QStringList names;
  for (const QJsonValue& n : f.value("over_limit_episodes").toArray())
    names << n.toString();
  return "## Force on the person\n\nThe largest contact force between robot or object and the "
         "person in each episode.\n\n" +
         header({"episodes measured", "max", "episodes over " + limit, "which"}) +
         row({QString::number(f.value("n").toInt()), quantity(f.value("max"), "N", 1),
              QString::number(f.value("over_limit").toInt()),
              names.isEmpty() ? QStringLiteral("–") : names.join(", ")}) +
         "\n![largest force on the person](" + kForcePlot + ")\n\n";
}

void savePng(const QImage& image, const QString& path) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || !image.save(&f, "PNG") || !f.commit())
    throw std::runtime_error(
        QString("%1: cannot write the plot: %2").arg(path, f.errorString()).toStdString());
}

std::vector<double> valuesOf(const std::vector<QJsonObject>& lines, const char* key) {
  std::vector<double> out;
  for (const QJsonObject& line : lines)
    if (line.value(key).isDouble())
      out.push_back(line.value(key).toDouble());
  return out;
}

void writePlots(const QDir& dir, const QJsonObject& summary,
                const std::vector<QJsonObject>& lines) {
  if (!dir.mkpath("plots"))
    throw std::runtime_error(dir.filePath("plots").toStdString() + ": cannot create");
  const QJsonObject per = summary.value("per_factor").toObject();
  for (const QString& factor : factorOrder(per)) {
    QStringList labels;
    std::vector<std::optional<double>> rates;
    std::vector<int> counts;
    for (const QJsonValue& v : per.value(factor).toArray()) {
      const QJsonObject o = v.toObject();
      labels << o.value("value").toString();
      const QJsonValue r = o.value("success_where_expected_rate");
      rates.push_back(r.isDouble() ? std::optional(r.toDouble()) : std::nullopt);
      counts.push_back(o.value("success_expected").toInt());
    }
    savePng(rateBarChart("Success where success is expected, by " + factor, labels, rates, counts),
            dir.filePath(factorPlot(factor)));
  }
  savePng(histogram("Final grasp error", "final error (m)", valuesOf(lines, "final_error_m")),
          dir.filePath(kErrorPlot));
  const double limit = summary.value("person_force_n").toObject().value("limit_n").toDouble();
  savePng(histogram("Largest force on the person per episode", "force (N)",
                    valuesOf(lines, "max_human_contact_force_n"), limit,
                    QString("limit %1 N").arg(limit)),
          dir.filePath(kForcePlot));
}

}  // namespace

QString reportMarkdown(const QJsonObject& s) {
  const QJsonValue seed = s.value("seed");
  const QJsonValue shard = s.value("shard");
  QString md = "# Handover bench\n\n";
  md += QString("Perception **%1**, population seed %2, %3.\n\n")
            .arg(s.value("perception").toVariant().toString(),
                 seed.isNull() ? QStringLiteral("– (scenario files)") : seed.toVariant().toString(),
                 shard.isNull() ? QString("all %1 episodes").arg(s.value("episodes_total").toInt())
                                : QString("shard %1 of a run of %2 episodes")
                                      .arg(shard.toString())
                                      .arg(s.value("episodes_total").toInt()));
  return md + overallSection(s) + factorSection(s) + failureSection(s) + errorSection(s) +
         phaseSection(s) + forceSection(s);
}

void writeReport(const QString& dir, const QJsonObject& summary,
                 const std::vector<QJsonObject>& lines) {
  writePlots(QDir(dir), summary, lines);
  const QString path = QDir(dir).filePath("report.md");
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(reportMarkdown(summary).toUtf8()) < 0 || !f.commit())
    throw std::runtime_error(QString("%1: %2").arg(path, f.errorString()).toStdString());
}

}  // namespace handover::bench
