#pragma once
// handover-console's command line: what to run and how to show it. Parsing is separate from
// the window so that tests check every option and every mistake without a window.

#include <QString>
#include <QStringList>
#include <optional>

#include "gui/session/session_config.h"

namespace handover::console {

struct ConsoleOptions {
  SessionConfig config;
  bool scenario_given = false;  ///< --scenario given (else the saved or default one).
  bool task_given = false;      ///< --task / --object / --place given.
  bool perception_given = false;
  bool speed_given = false;
  bool autostart = false;  ///< Start the chosen task at once.
  QString lang;            ///< UI and speech language ("de", "ru"; empty: saved or system).
  bool mute = false;       ///< No speech.
  QString screenshot;      ///< Write the window to this PNG when it quits.
  std::optional<double> quit_after_s;  ///< Quit this many wall seconds after the start.
  /// Quit when the autostarted episode ends (with its outcome as exit code 0/1).
  bool quit_when_done = false;
  QString settings_file;  ///< An INI file instead of the user's settings (tests, kiosks).
};

struct ParsedOptions {
  std::optional<ConsoleOptions> options;  ///< Empty: exit with `exit_code` after `message`.
  QString message;                        ///< Help, version or the error (names the option).
  int exit_code = 0;
};

/// `arguments` includes the program name (QCoreApplication::arguments()).
ParsedOptions parseConsoleOptions(const QStringList& arguments);

}  // namespace handover::console
