#include "runner/bench/summary.h"

#include <QJsonArray>
#include <map>
#include <set>

#include "engine/safety/safety_settings.h"
#include "runner/bench/episode_log.h"
#include "runner/bench/stats.h"

namespace handover::bench {

QStringList factorNames() {
  return {"task",   "object",   "arm",   "skin_tone", "height",
          "stance", "lighting", "shirt", "glove",     "behaviour"};
}

QStringList factorOrder(const QJsonObject& per_factor) {
  QStringList order;
  for (const QString& f : factorNames())
    if (per_factor.contains(f))
      order << f;
  for (const QString& f : per_factor.keys())  // Sorted.
    if (!order.contains(f))
      order << f;
  return order;
}

double personForceLimitN() {
  return safety::SafetySettings{}.force_limit_toward_human_n;
}

namespace {

/// What every group (all lines, one factor value) counts.
struct Tally {
  int n = 0;
  int as_expected = 0;
  int success_expected = 0;  ///< Episodes whose expected outcome is success …
  int success = 0;           ///< … and of those, the ones that succeeded.

  void add(const QJsonObject& line) {
    ++n;
    as_expected += line.value("matches_expected").toBool() ? 1 : 0;
    if (line.value("expected_outcome").toString() == QLatin1String("success")) {
      ++success_expected;
      success += line.value("success").toBool() ? 1 : 0;
    }
  }
};

QJsonValue rate(int count, int of) {
  return of > 0 ? QJsonValue(static_cast<double>(count) / of) : QJsonValue();
}

QJsonValue spreadJson(const std::vector<double>& values, bool with_max) {
  const auto s = spreadOf(values);
  if (!s) {
    QJsonObject none{{"n", 0}, {"median", QJsonValue()}, {"p95", QJsonValue()}};
    if (with_max)
      none["max"] = QJsonValue();
    return none;
  }
  QJsonObject o{{"n", s->n}, {"median", s->median}, {"p95", s->p95}};
  if (with_max)
    o["max"] = s->max;
  return o;
}

/// What the episode ended with, as the mismatch list says it.
QString outcomeOf(const QJsonObject& line) {
  if (line.value("success").toBool())
    return QStringLiteral("success");
  const QString failure = line.value("failure").toString();
  return failure.isEmpty() ? QStringLiteral("failed") : failure;
}

/// One value when all lines agree, the values joined with '+' otherwise (merge refuses mixes;
/// a summary of mixed lines says so rather than pick one).
QJsonValue common(const std::vector<QJsonObject>& lines, const char* key) {
  std::set<QString> seen;
  QJsonValue first;
  for (const QJsonObject& line : lines) {
    const QJsonValue v = line.value(key);
    if (v.isNull() || v.isUndefined())
      continue;
    if (seen.empty())
      first = v;
    seen.insert(v.toVariant().toString());
  }
  if (seen.size() <= 1)
    return first.isUndefined() ? QJsonValue() : first;
  return QStringList(seen.begin(), seen.end()).join('+');
}

QJsonObject overall(const Tally& all, int crashed) {
  return QJsonObject{
      {"episodes", all.n},
      {"as_expected", all.as_expected},
      {"success_expected", all.success_expected},
      {"success_where_expected", all.success},
      {"crashed", crashed},
  };
}

QJsonObject perFactor(const std::vector<QJsonObject>& lines) {
  const QStringList standard = factorNames();
  std::set<QString> names(standard.begin(), standard.end());
  for (const QJsonObject& line : lines)
    for (const QString& f : line.value("factors").toObject().keys())
      names.insert(f);
  QJsonObject out;
  for (const QString& factor : names) {
    std::map<QString, Tally> by_value;
    for (const QJsonObject& line : lines)
      by_value[line.value("factors").toObject().value(factor).toString("unknown")].add(line);
    QJsonArray values;
    for (const auto& [value, t] : by_value)
      values.append(QJsonObject{
          {"value", value},
          {"n", t.n},
          {"as_expected_rate", rate(t.as_expected, t.n)},
          {"success_expected", t.success_expected},
          {"success_where_expected_rate", rate(t.success, t.success_expected)},
      });
    out[factor] = values;
  }
  return out;
}

QJsonObject failureModes(const std::vector<QJsonObject>& lines) {
  std::map<QString, int> counts;
  QJsonArray mismatches;
  for (const QJsonObject& line : lines) {
    if (!line.value("success").toBool())
      ++counts[outcomeOf(line)];
    if (!line.value("matches_expected").toBool())
      mismatches.append(QJsonObject{{"scenario", line.value("scenario").toString()},
                                    {"expected", line.value("expected_outcome").toString()},
                                    {"got", outcomeOf(line)}});
  }
  QJsonObject by_name;
  for (const auto& [name, n] : counts)
    by_name[name] = n;
  return QJsonObject{{"counts", by_name}, {"mismatches", mismatches}};
}

QJsonArray phaseDurations(const std::vector<QJsonObject>& lines) {
  // A phase entered again (a retry) adds to the episode's time in it: the question is how long
  // an episode spends in each phase. Phases in the order they first appear.
  QStringList order;
  std::map<QString, std::vector<double>> per_phase;
  for (const QJsonObject& line : lines) {
    std::map<QString, double> episode;
    for (const QJsonValue& p : line.value("phase_durations").toArray()) {
      const QString phase = p.toObject().value("phase").toString();
      if (!order.contains(phase))
        order << phase;
      episode[phase] += p.toObject().value("duration_s").toDouble();
    }
    for (const auto& [phase, seconds] : episode)
      per_phase[phase].push_back(seconds);
  }
  QJsonArray out;
  for (const QString& phase : order) {
    QJsonObject o = spreadJson(per_phase[phase], false).toObject();
    o["phase"] = phase;
    out.append(o);
  }
  return out;
}

QJsonObject personForce(const std::vector<QJsonObject>& lines) {
  const double limit = personForceLimitN();
  double max = 0.0;
  int n = 0;
  QJsonArray over;
  for (const QJsonObject& line : lines) {
    const QJsonValue f = line.value("max_human_contact_force_n");
    if (!f.isDouble())
      continue;  // A crashed episode measured nothing.
    ++n;
    max = std::max(max, f.toDouble());
    if (f.toDouble() > limit)
      over.append(line.value("scenario").toString());
  }
  return QJsonObject{{"n", n},
                     {"max", n > 0 ? QJsonValue(max) : QJsonValue()},
                     {"limit_n", limit},
                     {"over_limit", over.size()},
                     {"over_limit_episodes", over}};
}

/// null when the lines hold every episode of the run; else the shards they come from.
QJsonValue shardOf(const std::vector<QJsonObject>& lines, qint64 total) {
  std::set<qint64> indices;
  std::set<QString> shards;
  for (const QJsonObject& line : lines) {
    indices.insert(line.value("index").toInteger());
    shards.insert(line.value("shard").toString());
  }
  if (static_cast<qint64>(indices.size()) == total)
    return QJsonValue();
  return QStringList(shards.begin(), shards.end()).join(',');
}

}  // namespace

QJsonObject summarize(const std::vector<QJsonObject>& unordered) {
  const std::vector<QJsonObject> lines = inEpisodeOrder(unordered);
  Tally all;
  int crashed = 0;
  std::vector<double> final_error;
  for (const QJsonObject& line : lines) {
    all.add(line);
    crashed += line.value("failure").toString() == QLatin1String("crashed") ? 1 : 0;
    if (line.value("final_error_m").isDouble())
      final_error.push_back(line.value("final_error_m").toDouble());
  }
  const QJsonValue total = common(lines, "episodes_total");
  const qint64 whole = total.isDouble() ? total.toInteger() : static_cast<qint64>(lines.size());
  const QJsonValue shard = shardOf(lines, whole);
  return QJsonObject{
      {"perception", common(lines, "perception")},
      {"seed", common(lines, "population_seed")},
      {"shard", shard},
      {"episodes_total", whole},
      {"complete", shard.isNull()},
      {"counts", overall(all, crashed)},
      {"as_expected_rate", rate(all.as_expected, all.n)},
      {"success_where_expected_rate", rate(all.success, all.success_expected)},
      {"per_factor", perFactor(lines)},
      {"failure_modes", failureModes(lines)},
      {"final_error_m", spreadJson(final_error, true)},
      {"phase_durations_s", phaseDurations(lines)},
      {"person_force_n", personForce(lines)},
  };
}

}  // namespace handover::bench
