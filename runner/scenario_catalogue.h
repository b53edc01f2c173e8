#pragma once
// The embedded simulation's scenario catalogue as the console's connection pane needs it:
// the names to choose from and what one scenario is about, without the simulator's types
// (the pane must not depend on sim/).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace handover::runner {

/// What the operator reads about a scenario before starting it.
struct ScenarioSummary {
  std::string name;
  std::string description;  ///< May be empty.
  std::string task;         ///< "to-human" / "from-human".
  std::string object;       ///< Catalogue ID or name, as the file says.
  std::string place;        ///< from-human's target place, as the file says (may be empty).
  std::uint64_t seed = 0;
  double duration_s = 0.0;
  std::string expected_outcome;  ///< "success" or a failure name.
};

/// The catalogue's names (resources/scenarios/*.json), sorted. Throws std::runtime_error when
/// there is no scenario folder.
std::vector<std::string> scenarioNames();

/// A name from scenarioNames() or a path to a scenario file. Throws std::invalid_argument
/// whose message names the file and the field when it cannot be read.
ScenarioSummary scenarioSummary(std::string_view name_or_path);

}  // namespace handover::runner
