// handover-sim: runs a scenario with a scripted robot and shows what happens — printed events,
// and with --dump the eye-in-hand and overview frames plus ground truth, so anyone can look at
// what the cameras see.
//
//   handover-sim --scenario NAME|FILE [--seed N] [--seconds S] [--dump DIR] [--dump-hz F]
//   handover-sim --population N --seed S --write DIR   (draws N scenarios, writes them as files)
//
// Exit 0 on a completed run, 2 on bad input (the message names what was wrong).
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <cstdio>
#include <optional>

#include "sim/render/render_error.h"
#include "sim/scenario/population.h"
#include "sim/scenario/scenario.h"
#include "sim/tools/frame_dump.h"
#include "sim/world/ground_truth.h"
#include "sim/world/scripted_robot.h"
#include "sim/world/sim_world.h"

using namespace handover;
using namespace handover::sim;

namespace {

[[noreturn]] void badInput(const QString& message) {
  std::fprintf(stderr, "handover-sim: %s\n", qPrintable(message));
  std::exit(2);
}

double positiveNumber(const QCommandLineParser& args, const char* name, double fallback) {
  if (!args.isSet(name))
    return fallback;
  bool ok = false;
  const double v = args.value(name).toDouble(&ok);
  if (!ok || !(v > 0.0))
    badInput(QString("--%1: expected a positive number, got '%2'").arg(name, args.value(name)));
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName("handover-sim");
  QCommandLineParser args;
  args.setApplicationDescription("Runs a simulated handover scenario with a scripted robot.");
  args.addHelpOption();
  args.addOptions({
      {"scenario", "Scenario name (resources/scenarios) or JSON file.", "name", "natural-giver"},
      {"seed", "Random seed (default: the scenario's).", "N"},
      {"seconds", "Simulated time to run (default: the scenario's duration).", "S"},
      {"dump", "Folder for frames (PNG) and ground truth (JSON).", "dir"},
      {"dump-hz", "Frames dumped per simulated second (default 5; the camera runs at 30).", "F"},
      {"list", "List the scenario names and exit."},
      {"population", "Draw N scenarios of population --seed (default 1) and write them to --write.",
       "N"},
      {"write", "Folder the drawn scenario files go to (with --population).", "dir"},
  });
  args.process(app);
  if (!args.positionalArguments().isEmpty())
    badInput("unexpected argument '" + args.positionalArguments().first() + "'");

  if (args.isSet("population") || args.isSet("write")) {
    if (!args.isSet("population") || !args.isSet("write"))
      badInput("--population N and --write DIR go together");
    bool ok = false;
    const qulonglong n = args.value("population").toULongLong(&ok);
    if (!ok || n == 0 || n > 1000000)
      badInput("--population: expected a count 1 … 1000000, got '" + args.value("population") +
               "'");
    qulonglong seed = 1;
    if (args.isSet("seed")) {
      seed = args.value("seed").toULongLong(&ok);
      if (!ok)
        badInput("--seed: expected a non-negative integer, got '" + args.value("seed") + "'");
    }
    try {
      const auto paths =
          writePopulation(drawPopulation(n, seed), args.value("write").toStdString());
      std::printf("handover-sim: wrote %zu scenarios of population %llu to %s\n", paths.size(),
                  seed, args.value("write").toUtf8().constData());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "handover-sim: %s\n", e.what());
      return 1;
    }
    return 0;
  }

  if (args.isSet("list")) {
    for (const std::string& name : scenarioNames())
      std::printf("%s\n", name.c_str());
    return 0;
  }

  try {
    const Scenario scenario = loadScenario(args.value("scenario").toStdString());
    SimWorldOptions options;
    if (args.isSet("seed")) {
      bool ok = false;
      options.seed = args.value("seed").toULongLong(&ok);
      if (!ok)
        badInput("--seed: expected a non-negative integer, got '" + args.value("seed") + "'");
    }
    const double seconds = positiveNumber(args, "seconds", scenario.duration_s);
    const double dump_hz = positiveNumber(args, "dump-hz", 5.0);
    std::optional<FrameDump> dump;
    if (args.isSet("dump"))
      dump.emplace(args.value("dump").toStdString());

    SimWorld world(scenario, options);
    ScriptedRobot robot(world);
    std::printf("scenario %s (seed %llu, %s, lighting %s): %s\n", scenario.name.c_str(),
                static_cast<unsigned long long>(world.seed()),
                std::string(taskName(scenario.task)).c_str(), scenario.lighting.c_str(),
                scenario.description.c_str());

    RgbdFrame eye, overview;
    const double dump_period = 1.0 / dump_hz;
    double next_dump = 0.0;
    int frames = 0, dumped = 0;
    std::string_view last_stage, last_activity;
    const SimObject* last_held = world.human().held();
    while (world.time_s() < seconds - 1e-9) {
      robot.update();
      world.step();
      const double t = world.time_s();
      if (robot.stage() != last_stage) {
        std::printf("%7.3f s  robot: %.*s\n", t, static_cast<int>(robot.stage().size()),
                    robot.stage().data());
        last_stage = robot.stage();
      }
      if (world.humanIntent().activity != last_activity) {
        last_activity = world.humanIntent().activity;
        std::printf("%7.3f s  human: %.*s\n", t, static_cast<int>(last_activity.size()),
                    last_activity.data());
      }
      if (world.human().held() != last_held) {
        last_held = world.human().held();
        std::printf("%7.3f s  human %s\n", t,
                    last_held ? ("takes " + last_held->spec().name).c_str() : "lets go");
      }
      if (dump && world.cameraFrameDue()) {
        world.renderEyeInHand(eye);
        ++frames;
        if (t + 1e-9 >= next_dump) {
          next_dump += dump_period;
          world.renderOverview(overview);
          dump->write("eye", dumped, eye);
          dump->write("overview", dumped, overview);
          dump->writeTruth(dumped, groundTruthJson(world));
          ++dumped;
        }
      }
    }
    const QJsonObject truth = groundTruthJson(world);
    const SimObject* held = world.human().held();
    std::printf("%7.3f s  end: the human holds %s; %s is at z = %.3f m\n", world.time_s(),
                held ? held->spec().name.c_str() : "nothing",
                world.taskObject().spec().name.c_str(),
                world.taskObject().T_world_object().translation().z());
    std::printf(
        "%7.3f s  end: tcp at %s, max contact force on the human %.1f N, %d frames rendered, %d "
        "dumped%s%s\n",
        world.time_s(),
        QJsonDocument(truth["robot"].toObject()["T_world_tcp"].toObject()["p"].toArray())
            .toJson(QJsonDocument::Compact)
            .constData(),
        world.contacts().maxHumanContactForce(), frames, dumped, dump ? " to " : "",
        dump ? dump->dir().c_str() : "");
    if (dump) {
      QJsonObject peaks;
      for (const auto& [pair, force] : world.contacts().peakForceByPair()) {
        peaks[QString::fromStdString(pair)] = force;
      }
      QJsonObject summary{{"scenario", QString::fromStdString(scenario.name)},
                          {"peak_force_by_pair_n", peaks},
                          {"seconds", world.time_s()},
                          {"frames_dumped", dumped},
                          {"final_truth", truth}};
      dump->writeSummary(summary);
    }
  } catch (const ScenarioError& e) {
    badInput(e.what());
  } catch (const RenderError& e) {
    std::fprintf(stderr, "handover-sim: rendering failed: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "handover-sim: %s\n", e.what());
    return 1;
  }
  return 0;
}
