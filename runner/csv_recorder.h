#pragma once
// The time series of one episode as CSV (spreadsheets and PlotJuggler open it): one row per
// control cycle, SI units, written atomically when the episode ends (QSaveFile), so a crash
// never leaves half a file.

#include <QByteArray>
#include <filesystem>

#include "engine/task/engine.h"

namespace handover::runner {

class CsvRecorder {
 public:
  CsvRecorder();
  void add(const task::EngineTelemetry& row);
  /// Writes DIR/timeseries.csv; throws std::runtime_error naming the file on failure.
  void save(const std::filesystem::path& dir) const;
  int rows() const { return rows_; }
  static const char* header();

 private:
  QByteArray text_;
  int rows_ = 0;
};

}  // namespace handover::runner
