#include "runner/bench/episode_pool.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QProcess>
#include <QTimer>
#include <algorithm>
#include <memory>

namespace handover::bench {

namespace {

/// One running episode: its process, its clock and its watchdog.
struct Running {
  const EpisodeJob* job = nullptr;
  std::unique_ptr<QProcess> process;
  std::unique_ptr<QTimer> watchdog;
  QElapsedTimer clock;
  bool timed_out = false;
  bool ended = false;
};

}  // namespace

bool runEpisodes(const std::vector<EpisodeJob>& jobs, const PoolSettings& settings,
                 const EpisodeDone& done) {
  if (jobs.empty())
    return true;
  QEventLoop loop;
  std::size_t next = 0;
  std::size_t ended = 0;
  std::vector<std::unique_ptr<Running>> running;

  std::function<void()> startNext;
  // Ends an episode once (a process that fails to start reports an error and no finished),
  // then fills its slot.
  const auto finish = [&](Running* r, ProcessEnd end) {
    if (r->ended)
      return;
    r->ended = true;
    r->watchdog->stop();
    end.wall_s = static_cast<double>(r->clock.nsecsElapsed()) * 1e-9;
    end.stdout_text = r->process->readAllStandardOutput();
    end.stderr_text = r->process->readAllStandardError();
    done(*r->job, end);
    ++ended;
    // Deleting a QProcess inside its own signal is not allowed: later.
    r->process.release()->deleteLater();
    r->watchdog.release()->deleteLater();
    if (ended == jobs.size())
      loop.quit();
    else
      startNext();
  };

  startNext = [&] {
    if (next >= jobs.size())
      return;
    auto r = std::make_unique<Running>();
    Running* raw = r.get();
    raw->job = &jobs[next++];
    raw->process = std::make_unique<QProcess>();
    raw->watchdog = std::make_unique<QTimer>();
    raw->watchdog->setSingleShot(true);
    QObject::connect(raw->watchdog.get(), &QTimer::timeout, [raw] {
      raw->timed_out = true;
      raw->process->kill();
    });
    QObject::connect(
        raw->process.get(), &QProcess::finished,
        [raw, &finish, &settings](int code, QProcess::ExitStatus status) {
          ProcessEnd end;
          end.exit_code = code;
          end.timed_out = raw->timed_out;
          end.crashed = !raw->timed_out && status == QProcess::CrashExit;
          if (raw->timed_out)
            end.error = QString("killed after %1 s without an outcome").arg(settings.timeout_s);
          else if (end.crashed)
            end.error = raw->process->errorString();
          finish(raw, end);
        });
    QObject::connect(raw->process.get(), &QProcess::errorOccurred,
                     [raw, &finish](QProcess::ProcessError error) {
                       if (error != QProcess::FailedToStart)
                         return;  // Crashes and kills also end in finished().
                       ProcessEnd end;
                       end.crashed = true;
                       end.error = "could not start: " + raw->process->errorString();
                       finish(raw, end);
                     });
    raw->process->setStandardInputFile(QProcess::nullDevice());
    raw->clock.start();
    raw->watchdog->start(static_cast<int>(std::min(settings.timeout_s * 1000.0, 2.0e9)));
    raw->process->start(settings.program, {"--scenario", raw->job->scenario_file, "--perception",
                                           settings.perception});
    running.push_back(std::move(r));
  };

  bool stopped = false;
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, [&] {
    if (settings.tick)
      settings.tick();
    if (!settings.stop || !settings.stop())
      return;
    stopped = true;
    poll.stop();
    for (const auto& r : running)
      if (!r->ended && r->process) {
        r->ended = true;
        r->process->disconnect();  // Its end is not an outcome.
        r->process->kill();
        r->process->waitForFinished(5000);
      }
    loop.quit();
  });
  poll.start(100);
  for (int i = 0; i < std::max(1, settings.jobs); ++i)
    startNext();
  // Every process may already have failed to start (reported inside start()).
  if (ended < jobs.size())
    loop.exec();
  // The ended processes' deleteLater, before the caller's next run piles up more.
  QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
  return !stopped;
}

}  // namespace handover::bench
