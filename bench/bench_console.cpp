// The console's GUI thread under load (issue 5): camera panes at 30 frames/s, 1 kHz force data
// in a 10 s window, an engine event every 100 ms — fed into the store by a thread that stands
// in for the engine, as the worker does. Prints the GUI thread's CPU use (% of one core) and
// how long an event takes from the store to the window (median, p95, max). Offscreen: Qt's
// offscreen platform paints into a real backing store, so painting costs what it costs.
//
//   build/bin/bench_console [--seconds 10]

#include <time.h>

#include <QApplication>
#include <QPainter>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>

#include "bench/bench_stats.h"
#include "gui/app/main_window.h"

using namespace handover;
using namespace handover::console;

namespace {

double threadCpuS() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/// A few distinct 640×480 frames, as a camera gives (the panes redraw each one).
std::vector<QImage> makeFrames(int n) {
  std::vector<QImage> frames;
  for (int i = 0; i < n; ++i) {
    QImage img(640, 480, QImage::Format_RGB888);
    QPainter p(&img);
    p.fillRect(img.rect(), QColor::fromHsv((i * 37) % 360, 120, 200));
    p.setBrush(Qt::white);
    p.drawEllipse(QPoint(100 + 20 * i, 240), 60, 60);
    frames.push_back(img);
  }
  return frames;
}

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  double seconds = 10.0;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--seconds") == 0)
      seconds = std::atof(argv[i + 1]);
  QApplication app(argc, argv);
  QTemporaryDir dir;
  QSettings settings(dir.filePath("bench.ini"), QSettings::IniFormat);
  ConsoleOptions options;
  MainWindow window(options, settings);
  window.resize(1600, 1000);
  window.show();
  SessionStore& store = window.store();
  store.beginEpisode("from-human");

  const std::vector<QImage> frames = makeFrames(8);
  std::atomic<bool> stop{false};
  std::thread feeder([&] {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    long sample = 0, frame = 0, event = 0;
    while (!stop.load()) {
      const double t = std::chrono::duration<double>(clock::now() - t0).count();
      for (; sample < static_cast<long>(t * 1000.0); ++sample) {  // 1 kHz force data
        const double ts = sample * 1e-3;
        PlotSample s;
        s.t_s = ts;
        s.err_x_m = static_cast<float>(0.05 * std::sin(ts));
        s.err_y_m = static_cast<float>(0.03 * std::cos(0.7 * ts));
        s.zone = 1;
        s.tcp_speed_mps = static_cast<float>(0.1 + 0.05 * std::sin(3 * ts));
        for (int k = 0; k < 6; ++k)
          s.wrench[k] = static_cast<float>((k < 3 ? 5.0 : 0.3) * std::sin(ts * (k + 1)) +
                                           0.2 * std::sin(ts * 97.0 * (k + 1)));
        s.force_limit_n = 25.0f;
        store.pushSample(s);
      }
      for (; frame < static_cast<long>(t * 30.0); ++frame) {  // camera panes at 30 frames/s
        const double ts = frame / 30.0;
        store.setPane(Pane::EyeRgb, frames[frame % frames.size()], ts);
        store.setPane(Pane::EyeDepth, frames[(frame + 3) % frames.size()], ts);
        store.setPane(Pane::Processed, frames[(frame + 5) % frames.size()], ts);
        if (frame % 3 == 0)
          store.setPane(Pane::Overview, frames[(frame + 1) % frames.size()], ts);
        ParameterSnapshot p;
        p.stamp_s = ts;
        p.phase = "track-object";
        p.p_world_target_m = Eigen::Vector3d(0.6 + 0.01 * std::sin(ts), 0.1, 0.8);
        p.zone = static_cast<int>(frame % 3);
        store.setParameters(p);
      }
      for (; event < static_cast<long>(t * 10.0); ++event) {  // an engine event every 100 ms
        task::EngineEvent e;
        e.kind = event % 5 == 0 ? task::EngineEvent::Kind::Announcement
                                : task::EngineEvent::Kind::Status;
        e.stamp_s = t;
        e.phase = "track-object";
        e.text = event % 5 == 0 ? "I see it. Please keep your hand still." : "status";
        store.pushEvent(e);
      }
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
  });

  // Warm up 1 s (first paints, font caches), then measure.
  double cpu0 = 0.0;
  std::chrono::steady_clock::time_point wall0;
  QTimer::singleShot(1000, [&] {
    cpu0 = threadCpuS();
    wall0 = std::chrono::steady_clock::now();
  });
  QTimer::singleShot(static_cast<int>((1.0 + seconds) * 1000.0), [&] { app.quit(); });
  QApplication::exec();
  const double cpu = threadCpuS() - cpu0;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  stop = true;
  feeder.join();

  std::vector<double> latency_ms;
  for (qint64 ns : window.eventLatenciesNs())
    latency_ms.push_back(ns * 1e-6);
  std::printf("bench_console: %.1f s, panes 30 fps (overview 10), force 1 kHz, window 1600x1000\n",
              wall);
  std::printf("  GUI thread CPU: %.1f %% of one core (budget 25 %%)\n", 100.0 * cpu / wall);
  std::printf(
      "  event -> window: median %.1f ms, p95 %.1f ms, max %.1f ms over %zu events (budget 50 "
      "ms)\n",
      bench::median(latency_ms), bench::percentile(latency_ms, 0.95),
      bench::percentile(latency_ms, 1.0), latency_ms.size());
  return 0;
}
