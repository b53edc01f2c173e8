#pragma once
// What the operator chose before pressing Start: where the robot is (the embedded simulation,
// later a robot over TCP), which task, and how fast the simulation may run.

#include <QString>
#include <cstdint>
#include <memory>
#include <optional>

#include "runner/episode.h"
#include "runner/episode_source.h"

namespace handover::console {

enum class Connection { EmbeddedSimulation, RobotOverTcp };

struct SessionConfig {
  Connection connection = Connection::EmbeddedSimulation;
  // Embedded simulation.
  QString scenario = QStringLiteral("natural-giver");
  std::optional<std::uint64_t> seed;  ///< Default: the scenario's.
  runner::PerceptionMode perception = runner::PerceptionMode::Vision;
  /// Simulated seconds per wall second; 0 = as fast as the CPU allows.
  double speed = 1.0;
  /// Overview camera frames per simulated second (each costs a render, ~10 ms).
  double overview_hz = 10.0;
  // Robot over TCP (a later issue): kept so the pane and settings have a place for it.
  QString robot_host = QStringLiteral("192.168.1.10");
  quint16 robot_port = 30010;
  // The task.
  QString task = QStringLiteral("from-human");  ///< "to-human" / "from-human".
  QString object;                               ///< ID or name; empty: the scenario's.
  QString place;                                ///< ID or name; empty: the scenario's.
};

/// The episode options for the embedded simulation; throws std::invalid_argument naming the
/// field when the configuration cannot run.
runner::EpisodeOptions episodeOptions(const SessionConfig& config);

/// The episode source the configuration's connection names, not yet started: the embedded
/// simulation (runner::SimEpisodeSource). Throws std::invalid_argument naming the field when
/// the configuration cannot run (a robot over TCP is not available yet: issue 19).
std::unique_ptr<runner::EpisodeSource> makeEpisodeSource(const SessionConfig& config);

}  // namespace handover::console
