#pragma once
// episodes.jsonl, one JSON object per line in episode order. While a run is going each ended
// episode is appended to episodes.partial.jsonl (in finishing order, flushed at once), so an
// interrupted run leaves what it finished and never a half-written episodes.jsonl; the whole
// file is written at the end, atomically, and the partial file removed.

#include <QFile>
#include <QJsonObject>
#include <QString>
#include <vector>

namespace handover::bench {

inline constexpr const char* kEpisodesFile = "episodes.jsonl";
inline constexpr const char* kPartialFile = "episodes.partial.jsonl";

/// Appends lines to DIR/episodes.partial.jsonl (truncated when opened).
class PartialLog {
 public:
  /// Throws std::runtime_error naming the file when it cannot be created.
  explicit PartialLog(const QString& dir);
  void append(const QJsonObject& line);
  /// Removes the file (the whole episodes.jsonl has been written).
  void remove();

 private:
  QFile file_;
};

/// The lines sorted by their "index" (then scenario), the order episodes.jsonl is in.
std::vector<QJsonObject> inEpisodeOrder(std::vector<QJsonObject> lines);

/// Writes `lines` to `path` whole or not at all (QSaveFile), in the order given. Throws
/// std::runtime_error naming the file.
void writeJsonLines(const QString& path, const std::vector<QJsonObject>& lines);

/// Reads a JSON-lines file. Throws std::invalid_argument naming the file and line that is not
/// a JSON object.
std::vector<QJsonObject> readJsonLines(const QString& path);

}  // namespace handover::bench
