#pragma once
// A population of handover scenarios drawn at random (issue 18): people of every skin tone,
// height, stance and handedness, every catalogue object, places, light and behaviours, each
// with the outcome a careful robot should reach, known from what was drawn. A draw is an
// ordinary scenario file (docs/scenarios.md), so any episode can be replayed with
// `handover-run --scenario FILE` and opened in the console; its "population" block records
// what was drawn, by factor, for handover-bench's per-factor report.
//
// Deterministic: scenario `index` of population `seed` is the same on every machine, whatever
// else is drawn (each draw has its own generator, seeded from seed and index).

#include <QJsonObject>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace handover::sim {

struct DrawnScenario {
  std::string name;  ///< "pop-<seed>-<index>", the file's stem.
  QJsonObject file;  ///< The scenario file as written (loadScenario reads it back).
  /// What was drawn, binned for reporting: task, skin_tone (Fitzpatrick I … VI), arm, object,
  /// stance, height, lighting, behaviour, shirt, glove. Also file["population"]["factors"].
  std::map<std::string, std::string> factors;
  std::string expected_outcome;
};

/// Draw `index` of population `seed`. Invalid draws (the person inside the table, a hand the
/// robot cannot reach, an obstacle on the hand) are drawn again, never clamped.
DrawnScenario drawScenario(std::uint64_t seed, std::size_t index);

/// Draws 0 … n−1 of population `seed`.
std::vector<DrawnScenario> drawPopulation(std::size_t n, std::uint64_t seed);

/// Writes DIR/<name>.json for each draw, each file whole or not at all (QSaveFile), creating
/// DIR. Returns the paths in order; throws std::runtime_error naming the file that failed.
std::vector<std::filesystem::path> writePopulation(const std::vector<DrawnScenario>& drawn,
                                                   const std::filesystem::path& dir);

}  // namespace handover::sim
