#include "gui/app/console_options.h"

#include <QCommandLineParser>
#include <QCoreApplication>

namespace handover::console {
namespace {

ParsedOptions fail(const QString& message) {
  ParsedOptions p;
  p.message = message;
  p.exit_code = 2;
  return p;
}

}  // namespace

ParsedOptions parseConsoleOptions(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(QCoreApplication::translate(
      "ConsoleOptions",
      "Operator console of the handover robot: hands objects to a person's hand and takes them "
      "from it. Runs on the embedded simulation by default."));
  const QCommandLineOption help = parser.addHelpOption();
  const QCommandLineOption version = parser.addVersionOption();
  const QCommandLineOption scenario(QStringLiteral("scenario"),
                                    "Scenario name or file (see docs/scenarios.md).", "NAME");
  const QCommandLineOption task(QStringLiteral("task"), "to-human or from-human.", "TASK");
  const QCommandLineOption object(QStringLiteral("object"),
                                  "Object ID or name (resources/objects.json).", "OBJ");
  const QCommandLineOption place(QStringLiteral("place"),
                                 "Target place ID or name (resources/workcell.json).", "PLACE");
  const QCommandLineOption seed(QStringLiteral("seed"), "Random seed of the scenario.", "N");
  const QCommandLineOption perception(QStringLiteral("perception"), "vision (default) or truth.",
                                      "MODE");
  const QCommandLineOption speed(QStringLiteral("speed"),
                                 "Simulated seconds per second; 0 = as fast as possible.", "X");
  const QCommandLineOption autostart(QStringLiteral("autostart"), "Start the chosen task at once.");
  const QCommandLineOption lang(QStringLiteral("lang"),
                                "Language of the window and the speech (en, de, ru).", "CODE");
  const QCommandLineOption mute(QStringLiteral("mute"), "No speech.");
  const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                      "Write the window to FILE (PNG) on quit.", "FILE");
  const QCommandLineOption quit_after(QStringLiteral("quit-after"), "Quit after S seconds.", "S");
  const QCommandLineOption quit_when_done(QStringLiteral("quit-when-done"),
                                          "Quit when the started task ends (exit 0 on success).");
  const QCommandLineOption settings(QStringLiteral("settings"),
                                    "Settings INI file instead of the user's.", "FILE");
  parser.addOptions({scenario, task, object, place, seed, perception, speed, autostart, lang, mute,
                     screenshot, quit_after, quit_when_done, settings});
  if (!parser.parse(arguments))
    return fail(parser.errorText());
  if (parser.isSet(help)) {
    ParsedOptions p;
    p.message = parser.helpText();
    return p;
  }
  if (parser.isSet(version)) {
    ParsedOptions p;
    p.message = QCoreApplication::applicationName() + ' ' + QCoreApplication::applicationVersion();
    return p;
  }
  if (!parser.positionalArguments().isEmpty())
    return fail(
        QStringLiteral("unexpected argument '%1'").arg(parser.positionalArguments().first()));

  ConsoleOptions o;
  if (parser.isSet(scenario)) {
    o.config.scenario = parser.value(scenario);
    o.scenario_given = true;
  }
  if (parser.isSet(task)) {
    const QString t = parser.value(task);
    if (t != "to-human" && t != "from-human")
      return fail(QStringLiteral("--task: '%1' is neither to-human nor from-human").arg(t));
    o.config.task = t;
    o.task_given = true;
  }
  if (parser.isSet(object)) {
    o.config.object = parser.value(object);
    o.task_given = true;
  }
  if (parser.isSet(place)) {
    o.config.place = parser.value(place);
    o.task_given = true;
  }
  if (parser.isSet(seed)) {
    bool ok = false;
    const qulonglong n = parser.value(seed).toULongLong(&ok);
    if (!ok)
      return fail(
          QStringLiteral("--seed: '%1' is not a non-negative integer").arg(parser.value(seed)));
    o.config.seed = n;
  }
  if (parser.isSet(perception)) {
    const QString m = parser.value(perception);
    o.perception_given = true;
    if (m == "vision")
      o.config.perception = runner::PerceptionMode::Vision;
    else if (m == "truth")
      o.config.perception = runner::PerceptionMode::Truth;
    else
      return fail(QStringLiteral("--perception: '%1' is neither vision nor truth").arg(m));
  }
  if (parser.isSet(speed)) {
    bool ok = false;
    const double x = parser.value(speed).toDouble(&ok);
    if (!ok || x < 0.0 || x > 1000.0)
      return fail(
          QStringLiteral("--speed: '%1' is not a number from 0 to 1000").arg(parser.value(speed)));
    o.config.speed = x;
    o.speed_given = true;
  }
  o.autostart = parser.isSet(autostart);
  o.lang = parser.value(lang);
  if (!o.lang.isEmpty() && o.lang != "en" && o.lang != "de" && o.lang != "ru")
    return fail(QStringLiteral("--lang: '%1' is not one of en, de, ru").arg(o.lang));
  o.mute = parser.isSet(mute);
  o.screenshot = parser.value(screenshot);
  if (!o.screenshot.isEmpty() && !o.screenshot.endsWith(".png", Qt::CaseInsensitive))
    return fail(QStringLiteral("--screenshot: '%1' must end in .png").arg(o.screenshot));
  if (parser.isSet(quit_after)) {
    bool ok = false;
    const double s = parser.value(quit_after).toDouble(&ok);
    if (!ok || s < 0.0)
      return fail(QStringLiteral("--quit-after: '%1' is not a number of seconds ≥ 0")
                      .arg(parser.value(quit_after)));
    o.quit_after_s = s;
  }
  o.quit_when_done = parser.isSet(quit_when_done);
  o.settings_file = parser.value(settings);
  ParsedOptions p;
  p.options = o;
  return p;
}

}  // namespace handover::console
