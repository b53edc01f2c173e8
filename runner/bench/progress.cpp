#include "runner/bench/progress.h"

#include <algorithm>
#include <cmath>

namespace handover::bench {

Progress::Progress(std::FILE* out, bool terminal, int total)
    : out_(out), terminal_(terminal), total_(total) {
  elapsed_.start();
  if (terminal_)
    draw();
}

void Progress::draw() {
  drawn_s_ = elapsed_.elapsed() / 1000;
  const QString line = status(done_, total_, unexpected_, crashed_, elapsed_.elapsed() * 1e-3);
  // \x1b[K clears what a longer previous line left.
  std::fprintf(out_, "\r%s\x1b[K", qPrintable(line));
  std::fflush(out_);
}

void Progress::tick() {
  if (terminal_ && elapsed_.elapsed() / 1000 != drawn_s_)
    draw();
}

QString Progress::clock(double seconds) {
  const auto s = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  if (s >= 3600)
    return QString("%1:%2:%3")
        .arg(s / 3600)
        .arg(s / 60 % 60, 2, 10, QChar('0'))
        .arg(s % 60, 2, 10, QChar('0'));
  return QString("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QChar('0'));
}

QString Progress::status(int done, int total, int unexpected, int crashed, double elapsed_s) {
  constexpr int kWidth = 24;
  const int filled = total > 0 ? done * kWidth / total : kWidth;
  const QString bar = QString(filled, '#') + QString(kWidth - filled, '.');
  const QString eta = done > 0 ? clock(elapsed_s / done * (total - done)) : QStringLiteral("-:--");
  return QString("[%1] %2/%3  not as expected %4  crashed %5  elapsed %6  ETA %7")
      .arg(bar)
      .arg(done)
      .arg(total)
      .arg(unexpected)
      .arg(crashed)
      .arg(clock(elapsed_s), eta);
}

void Progress::episodeEnded(const QString& name, bool as_expected, bool crashed) {
  ++done_;
  unexpected_ += as_expected ? 0 : 1;
  crashed_ += crashed ? 1 : 0;
  if (terminal_) {
    draw();
    return;
  }
  const QString line = status(done_, total_, unexpected_, crashed_, elapsed_.elapsed() * 1e-3);
  std::fprintf(out_, "handover-bench: %s %s  %s\n", qPrintable(name),
               crashed ? "crashed" : (as_expected ? "as expected" : "NOT as expected"),
               qPrintable(line.mid(line.indexOf(']') + 2)));
  std::fflush(out_);
}

void Progress::finish() {
  if (terminal_) {
    std::fputc('\n', out_);
    std::fflush(out_);
  }
}

}  // namespace handover::bench
