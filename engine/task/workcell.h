#pragma once
// The engine's description of its workcell: the object database and the named places, read
// from shipped resources (the same files a real installation edits), never from the simulator.

#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "engine/task/task_spec.h"

namespace handover::task {

struct Workcell {
  std::vector<ObjectInfo> objects;
  std::vector<PlaceInfo> places;
  double table_top_z_m = 0.50;

  /// By id (digits) or name (case-insensitive).
  const ObjectInfo* findObject(std::string_view id_or_name) const;
  const PlaceInfo* findPlace(std::string_view id_or_name) const;
};

/// Reads objects.json and places.json from `dir` (default resourceDir()). Throws
/// std::runtime_error naming the file and the field on any problem.
Workcell loadWorkcell(const std::filesystem::path& dir);
Workcell loadWorkcell();

}  // namespace handover::task
