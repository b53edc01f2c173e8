#pragma once
// The object catalogue (resources/objects.json): what the robot hands over or takes. The
// operator picks an object by id or name (000 §3); textured objects serve the SIFT surface
// task, single-coloured ones the model-free carried-object task (000 Fig. 12).

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/resources.h"
#include "sim/scenario/scenario_error.h"

namespace handover::sim {

enum class ObjectShape { Box, Cylinder };

/// Grip force the catalogue is checked against: every object must hold in a two-finger grip of
/// this force with a safety factor of 1.5 (μ · 2 · F ≥ 1.5 · m · g).
inline constexpr double kReferenceGripForce_n = 20.0;
inline constexpr double kGripSafetyFactor = 1.5;

struct ObjectSpec {
  int id = 0;
  std::string name;  ///< Unique, lower-case-dashes.
  ObjectShape shape = ObjectShape::Box;
  /// Full extents of the bounding box, object frame (z up as it stands): box [x, y, z];
  /// cylinder [diameter, diameter, height] (the file gives [diameter, height]).
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  double mass_kg = 0.0;
  double friction = 0.9;
  bool textured = false;  ///< Carries a procedural pattern (seeded by texture_seed).
  std::uint64_t texture_seed = 0;
  Eigen::Vector3f colour_rgb{0.5f, 0.5f, 0.5f};  ///< Linear 0..1; base tint when textured.

  /// Half-sizes in the DrawItem convention (box half-extents; cylinder radius, radius,
  /// half-height).
  Eigen::Vector3d halfExtents() const { return size_m / 2.0; }
  /// Narrowest horizontal width a two-finger gripper can close across (upright object).
  double graspWidth() const { return std::min(size_m.x(), size_m.y()); }
  bool fitsGripper(double opening_m) const { return graspWidth() < opening_m; }
};

/// Throws ScenarioError naming the file and the field ("objects[3].mass_kg").
std::vector<ObjectSpec> loadObjectCatalog(const std::filesystem::path& file = resourceDir() /
                                                                              "objects.json");

/// By id (when `id_or_name` is all digits) or by name, case-insensitive; nullptr if absent.
const ObjectSpec* findObject(const std::vector<ObjectSpec>& catalog, std::string_view id_or_name);

}  // namespace handover::sim
