#pragma once
// The bench's progress on stderr: one line redrawn in place on a terminal (done/total, not as
// expected, crashed, elapsed, ETA); on a pipe or a batch log, where "\r" would pile up, one
// plain line per finished episode.

#include <QElapsedTimer>
#include <QString>
#include <cstdio>

namespace handover::bench {

class Progress {
 public:
  /// `terminal`: redraw one line (pass isatty(stderr)).
  Progress(std::FILE* out, bool terminal, int total);
  /// One episode ended; `name` is its scenario, shown in plain mode.
  void episodeEnded(const QString& name, bool as_expected, bool crashed);
  /// Redraws the terminal line when its clock has moved a second (nothing in plain mode).
  void tick();
  /// Ends the line on a terminal.
  void finish();

  /// The status text after `done` of `total` in `elapsed_s`; the ETA assumes the remaining
  /// episodes take as long on average as the finished ones.
  static QString status(int done, int total, int unexpected, int crashed, double elapsed_s);
  /// "1:05" / "1:02:05".
  static QString clock(double seconds);

 private:
  std::FILE* out_;
  bool terminal_;
  int total_;
  int done_ = 0, unexpected_ = 0, crashed_ = 0;
  QElapsedTimer elapsed_;
  qint64 drawn_s_ = 0;
  void draw();
};

}  // namespace handover::bench
