#pragma once
// Where the fixed furniture and the named target places are. World = robot base frame, z up.
// The robot stands on a pedestal, so the floor is below the world origin.

#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>

namespace handover::sim {

inline constexpr double kFloorZ = -0.25;    // m, robot pedestal height below the base frame
inline constexpr double kTableTopZ = 0.50;  // m, a 0.75 m high table
inline constexpr double kConveyorTopZ = 0.45;

/// A place the robot can put an object down (the "from the human" task's target).
struct Place {
  int id;
  std::string_view name;
  Eigen::Vector3d position_world;  ///< Centre of the spot on the surface.
  std::string_view description;
};

std::span<const Place> places();
/// By ID (digits) or name (case-insensitive); nullptr when there is no such place.
const Place* findPlace(std::string_view id_or_name);

}  // namespace handover::sim
