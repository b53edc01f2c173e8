#pragma once
// The one error type of scenario and catalogue files: it always names the file and, where
// there is one, the field, so a typo in a JSON file points at itself.

#include <stdexcept>
#include <string>

namespace handover::sim {

struct ScenarioError : std::runtime_error {
  /// what() is "<file>: field '<field>': <detail>", or "<file>: <detail>" when field is empty.
  ScenarioError(std::string file_path, std::string field_path, const std::string& detail);

  std::string file;   ///< The file being read.
  std::string field;  ///< Dotted path of the offending field ("behaviour.give.delay_s"), or "".
};

}  // namespace handover::sim
