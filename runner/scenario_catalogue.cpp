#include "runner/scenario_catalogue.h"

#include <stdexcept>

#include "sim/scenario/scenario.h"

namespace handover::runner {

std::vector<std::string> scenarioNames() {
  return sim::scenarioNames();
}

ScenarioSummary scenarioSummary(std::string_view name_or_path) {
  sim::Scenario s;
  try {
    s = sim::loadScenario(name_or_path);
  } catch (const sim::ScenarioError& e) {
    throw std::invalid_argument(e.what());  // "<file>: field '<field>': <detail>"
  }
  ScenarioSummary summary;
  summary.name = s.name;
  summary.description = s.description;
  summary.task = std::string(sim::taskName(s.task));
  summary.object = s.object;
  summary.place = s.place;
  summary.seed = s.seed;
  summary.duration_s = s.duration_s;
  summary.expected_outcome = s.expected_outcome;
  return summary;
}

}  // namespace handover::runner
