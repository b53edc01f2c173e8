#pragma once
// A strict reader of JSON objects: every field read is typed and range-checked, and finish()
// rejects keys nobody asked for, so typos in hand-written files never pass silently.
// All failures throw ScenarioError naming the file and the dotted field path.

#include <Eigen/Core>
#include <QJsonObject>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/scenario/scenario_error.h"

namespace handover::sim::json {

/// Allowed interval of a number; describe() words it for error messages.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  ///< true: min itself is not allowed (> instead of ≥).

  static Range atLeast(double v) { return {v, std::numeric_limits<double>::infinity(), false}; }
  static Range above(double v) { return {v, std::numeric_limits<double>::infinity(), true}; }
  static Range between(double lo, double hi) { return {lo, hi, false}; }
  static Range any() { return {}; }

  bool contains(double v) const;
  std::string describe() const;  ///< "a number ≥ 0", "a number in [0, 1]", ...
};

/// Reads the JSON document in `file` (throws for a missing file or bad JSON, with the offset).
QJsonObject readDocument(const std::filesystem::path& file);

/// One JSON object being read field by field.
class Node {
 public:
  Node(QJsonObject object, std::string file, std::string path);

  const std::string& file() const { return file_; }
  /// Dotted path of `key` inside this object ("behaviour.give" + "delay_s").
  std::string fieldPath(std::string_view key) const;

  bool has(std::string_view key);

  double number(std::string_view key, const Range& range);
  double number(std::string_view key, const Range& range, double fallback);
  std::uint64_t unsignedInteger(std::string_view key, std::uint64_t max);
  int integer(std::string_view key, int min, int max);
  bool boolean(std::string_view key);
  bool boolean(std::string_view key, bool fallback);
  std::string string(std::string_view key);
  std::string string(std::string_view key, std::string_view fallback);
  /// A fixed-length array of numbers, each in `range`.
  std::vector<double> numbers(std::string_view key, std::size_t count, const Range& range);
  Eigen::Vector3d vector3(std::string_view key, const Range& range);
  Eigen::Vector3d vector3(std::string_view key, const Range& range,
                          const Eigen::Vector3d& fallback);
  /// An RGB colour with components in [0, 1].
  Eigen::Vector3f colour(std::string_view key);
  Eigen::Vector3f colour(std::string_view key, const Eigen::Vector3f& fallback);

  /// A string that must be one of `choices`.
  template <typename E>
  E choice(std::string_view key, std::initializer_list<std::pair<std::string_view, E>> choices);
  template <typename E>
  E choice(std::string_view key, std::initializer_list<std::pair<std::string_view, E>> choices,
           E fallback);

  Node object(std::string_view key);
  std::optional<Node> optionalObject(std::string_view key);
  /// An object whose every value is a non-empty string (free keys: labels, not settings).
  std::map<std::string, std::string> stringMap(std::string_view key);
  /// An array whose elements are all objects; element paths read "key[3]".
  std::vector<Node> objects(std::string_view key);

  /// Throws for the first key that no accessor asked about (suggesting the nearest known key).
  void finish() const;

  [[noreturn]] void fail(std::string_view key, const std::string& detail) const;
  /// "expected <what>, got <value as written>".
  [[noreturn]] void failExpected(std::string_view key, std::string_view what) const;

 private:
  QJsonValue require(std::string_view key, std::string_view what);
  std::string chooseString(std::string_view key, const std::vector<std::string_view>& names);

  QJsonObject object_;
  std::string file_;
  std::string path_;
  std::set<std::string, std::less<>> known_;
};

template <typename E>
E Node::choice(std::string_view key,
               std::initializer_list<std::pair<std::string_view, E>> choices) {
  std::vector<std::string_view> names;
  for (const auto& c : choices)
    names.push_back(c.first);
  const std::string value = chooseString(key, names);
  for (const auto& c : choices) {
    if (c.first == value)
      return c.second;
  }
  return choices.begin()->second;  // unreachable: chooseString threw
}

template <typename E>
E Node::choice(std::string_view key, std::initializer_list<std::pair<std::string_view, E>> choices,
               E fallback) {
  if (!has(key))
    return fallback;
  return choice(key, choices);
}

}  // namespace handover::sim::json
