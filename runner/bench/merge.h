#pragma once
// Shards back into one run: their episode lines, checked to be parts of the same run (one
// perception mode, one population, no episode twice), in episode order.

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <utility>
#include <vector>

namespace handover::bench {

/// Each shard's lines with where they came from (named in the errors).
using ShardLines = std::pair<QString, std::vector<QJsonObject>>;

/// Throws std::invalid_argument, naming the shards and the episode, for an episode (scenario and
/// perception) in two shards or twice in one, mixed perception modes, or shards of different
/// runs (another population seed or episode count).
std::vector<QJsonObject> mergeLines(const std::vector<ShardLines>& shards);

/// Reads DIR/episodes.jsonl of each directory and merges them. Throws std::invalid_argument
/// naming the directory that has none (pointing at episodes.partial.jsonl when the run was
/// interrupted).
std::vector<QJsonObject> mergeDirectories(const QStringList& dirs);

}  // namespace handover::bench
