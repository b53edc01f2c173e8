#pragma once
// summary.json: what a bench run found, computed from its episode lines alone (no clock, no
// host, no file paths), so merging shards' lines gives the summary of the unsharded run.

#include <QJsonObject>
#include <QStringList>
#include <vector>

namespace handover::bench {

/// The factors every population draw and catalogue file has, in report order.
QStringList factorNames();

/// The factors of a summary's per_factor in report order: factorNames() first, then any other
/// a generator drew (alphabetically).
QStringList factorOrder(const QJsonObject& per_factor);

/// The largest force on the person a handover may press with: SF_force's limit toward the
/// human (engine/safety/safety_settings.h, 25 N), the line on the force histogram.
double personForceLimitN();

/// Groups by every factor any line carries (a line without one counts as "unknown").
/// Fields: perception, seed (the population's; null for catalogue files), shard (null when the
/// lines are the whole run, else the shards they come from, "K/M"), episodes_total, complete,
/// counts, as_expected_rate, success_where_expected_rate, per_factor, failure_modes,
/// final_error_m, phase_durations_s, person_force_n. Rates are null when nothing is counted.
QJsonObject summarize(const std::vector<QJsonObject>& lines);

}  // namespace handover::bench
