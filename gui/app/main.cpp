// handover-console: the operator's window on the embedded simulation (or, later, a robot over
// TCP). Exit codes: 0 normal quit (or success with --quit-when-done), 1 the task failed
// (--quit-when-done), 2 bad command line.

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTimer>
#include <QTranslator>
#include <cstdio>
#include <memory>

#include "gui/app/console_options.h"
#include "gui/app/main_window.h"

using handover::console::MainWindow;

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("handover");
  QApplication::setApplicationName("handover-console");
  QApplication::setApplicationVersion("0.1.0");

  const handover::console::ParsedOptions parsed =
      handover::console::parseConsoleOptions(QApplication::arguments());
  if (!parsed.options) {
    std::fprintf(parsed.exit_code == 0 ? stdout : stderr, "%s\n", qPrintable(parsed.message));
    return parsed.exit_code;
  }
  const handover::console::ConsoleOptions& options = *parsed.options;

  std::unique_ptr<QSettings> settings =
      options.settings_file.isEmpty()
          ? std::make_unique<QSettings>()
          : std::make_unique<QSettings>(options.settings_file, QSettings::IniFormat);

  // One language for the window and the voice: --lang, else the saved one, else the system's
  // when we ship it, else English (the source strings).
  handover::console::ConsoleOptions resolved = options;
  if (resolved.lang.isEmpty())
    resolved.lang = settings->value("language").toString();
  if (resolved.lang.isEmpty()) {
    const QString system = QLocale::system().name().left(2);
    resolved.lang = system == "de" || system == "ru" ? system : QStringLiteral("en");
  }
  QTranslator ours, qt_base;
  if (resolved.lang != "en") {
    if (!ours.load(QStringLiteral(":/i18n/handover_%1.qm").arg(resolved.lang)))
      std::fprintf(stderr,
                   "handover-console: no %s translation built in; the window stays English\n",
                   qPrintable(resolved.lang));
    else
      QApplication::installTranslator(&ours);
    // Qt's own dialogs and shortcuts' names, when Debian's qt6-translations-l10n is installed.
    if (qt_base.load(QStringLiteral("qtbase_%1").arg(resolved.lang),
                     QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
      QApplication::installTranslator(&qt_base);
  }

  std::unique_ptr<MainWindow> window;
  try {
    window = std::make_unique<MainWindow>(resolved, *settings);
  } catch (const std::exception& e) {
    // A broken shipped resource (object database, places): say which, do not crash.
    std::fprintf(stderr, "handover-console: %s\n", e.what());
    return 2;
  }
  window->show();

  int exit_code = 0;
  const auto quit = [&] {
    if (!options.screenshot.isEmpty()) {
      const QFileInfo file(options.screenshot);
      QDir().mkpath(file.absolutePath());
      window->refresh();
      if (!window->grab().save(options.screenshot, "PNG"))
        std::fprintf(stderr, "handover-console: cannot write --screenshot %s\n",
                     qPrintable(options.screenshot));
    }
    window->close();
    QApplication::exit(exit_code);
  };
  if (options.quit_after_s)
    QTimer::singleShot(static_cast<int>(*options.quit_after_s * 1000.0), window.get(), quit);
  if (options.quit_when_done)
    QObject::connect(window.get(), &MainWindow::episodeEnded, window.get(), [&](bool success) {
      exit_code = success ? 0 : 1;
      quit();
    });
  if (options.quit_when_done)
    QObject::connect(window.get(), &MainWindow::startRejected, window.get(), [&](const QString& m) {
      std::fprintf(stderr, "handover-console: %s\n", qPrintable(m));
      exit_code = 2;
      quit();
    });
  if (options.autostart)
    QTimer::singleShot(0, window.get(), [&] { window->startTask(); });
  const int rc = QApplication::exec();
  return rc != 0 ? rc : exit_code;
}
