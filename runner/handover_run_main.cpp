// handover-run: one episode on the simulated workcell, headless. Prints one JSON outcome
// (DESIGN.md "Outcome of one episode"); --record DIR also writes the time series as CSV and
// each announcement as a WAV file (DIR/announce_NN_<t>s.wav, indexed in announcements.csv), in
// the language --lang chooses.
// Exit 0 on success, 1 when the task failed, 2 on bad input.

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonDocument>
#include <QTranslator>
#include <cstdio>
#include <exception>

#include "runner/csv_recorder.h"
#include "runner/episode.h"
#include "voice/announcement_recorder.h"
#include "voice/voice_settings.h"

using namespace handover;

namespace {

int badInput(const QString& message) {
  std::fprintf(stderr, "handover-run: %s\n", qPrintable(message));
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName("handover-run");
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Runs one handover episode on the simulated robot and human and prints its outcome.");
  parser.addHelpOption();
  const QCommandLineOption task(QStringLiteral("task"),
                                "to-human or from-human (default: the scenario's).", "TASK");
  const QCommandLineOption object(QStringLiteral("object"),
                                  "Object ID or name (default: the scenario's).", "ID|NAME");
  const QCommandLineOption place(QStringLiteral("place"), "Target place ID or name (from-human).",
                                 "ID|NAME");
  const QCommandLineOption scenario(QStringLiteral("scenario"), "Scenario name or JSON file.",
                                    "NAME|FILE", "natural-giver");
  const QCommandLineOption seed(QStringLiteral("seed"), "Random seed (default: the scenario's).",
                                "N");
  const QCommandLineOption perception(QStringLiteral("perception"),
                                      "vision (rendered frames) or truth.", "MODE", "vision");
  const QCommandLineOption json(QStringLiteral("json"),
                                "Print the outcome as one JSON line (the default).");
  const QCommandLineOption record(
      QStringLiteral("record"),
      "Write DIR/timeseries.csv, and each announcement as DIR/announce_NN_<t>s.wav.", "DIR");
  const QCommandLineOption lang(QStringLiteral("lang"),
                                "Language of the recorded announcements: en, de or ru.", "CODE",
                                "en");
  const QCommandLineOption arm_model(QStringLiteral("arm-model"), "The engine's arm model file.",
                                     "FILE");
  parser.addOptions(
      {task, object, place, scenario, seed, perception, json, record, lang, arm_model});
  if (!parser.parse(app.arguments()))
    return badInput(parser.errorText());
  if (parser.isSet("help")) {
    std::fputs(qPrintable(parser.helpText()), stdout);
    return 0;
  }
  if (!parser.positionalArguments().isEmpty())
    return badInput("unexpected argument '" + parser.positionalArguments().first() + "'");

  runner::EpisodeOptions options;
  options.scenario = parser.value(scenario).toStdString();
  if (parser.isSet(seed)) {
    bool ok = false;
    const qulonglong n = parser.value(seed).toULongLong(&ok);
    if (!ok)
      return badInput("--seed: '" + parser.value(seed) + "' is not a non-negative integer");
    options.seed = n;
  }
  const QString mode = parser.value(perception);
  if (mode == "vision")
    options.perception = runner::PerceptionMode::Vision;
  else if (mode == "truth")
    options.perception = runner::PerceptionMode::Truth;
  else
    return badInput("--perception: '" + mode + "' is neither vision nor truth");
  if (parser.isSet(task))
    options.task = parser.value(task).toStdString();
  if (parser.isSet(object))
    options.object = parser.value(object).toStdString();
  if (parser.isSet(place))
    options.place = parser.value(place).toStdString();
  if (parser.isSet(arm_model))
    options.arm_model = parser.value(arm_model).toStdString();

  voice::VoiceSettings speech;
  speech.language = parser.value(lang);
  if (speech.language != QLatin1String(voice::espeakVoiceFor(speech.language)))
    return badInput("--lang: '" + speech.language + "' is none of en, de, ru");
  // The translations are compiled in as :/i18n/handover_<lang>.qm (translations/); a build
  // without one records in English, with the English voice.
  const bool recording = parser.isSet(record);
  QTranslator translator;
  if (recording && speech.language != QLatin1String("en")) {
    if (translator.load(":/i18n/handover_" + speech.language + ".qm")) {
      QCoreApplication::installTranslator(&translator);
    } else {
      std::fprintf(stderr, "handover-run: no %s translation built in: announcements in English\n",
                   qPrintable(speech.language));
      speech.language = QStringLiteral("en");
    }
  }

  runner::CsvRecorder recorder;
  voice::AnnouncementRecorder said;
  std::size_t announced = 0;
  try {
    const runner::EpisodeResult result =
        runner::runEpisode(options, [&](const task::Engine& engine) {
          if (!recording)
            return;
          recorder.add(engine.telemetry());
          // New announcements this cycle, at its time (the time series' clock).
          const auto& texts = engine.outcome().announcements;
          for (; announced < texts.size(); ++announced)
            said.add(engine.telemetry().stamp_s, texts[announced]);
        });
    if (recording) {
      recorder.save(parser.value(record).toStdString());
      said.save(parser.value(record).toStdString(), speech);
    }
    const QByteArray line =
        QJsonDocument(runner::outcomeJson(result)).toJson(QJsonDocument::Compact);
    std::printf("%s\n", line.constData());
    return result.engine.success ? 0 : 1;
  } catch (const std::invalid_argument& e) {
    return badInput(e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "handover-run: %s\n", e.what());
    return 1;
  }
}
