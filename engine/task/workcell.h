#pragma once
// The engine's description of its workcell: the object database (objects.json), the named
// places and the cell's geometry (workcell.json: the table, the view poses, the waypoints, the
// robot's reach), read from shipped resources — the same files a real installation edits —
// never from the simulator.

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/task/task_spec.h"

namespace handover::task {

/// The cell's fixed geometry, world = the robot's base frame (workcell.json says why each is
/// where it is). Nothing here depends on where a person stands: the phases compute every pose
/// about a person from what the robot perceives, and use these only as where to look first.
struct WorkcellGeometry {
  double table_top_z_m = 0.0;
  Eigen::AlignedBox2d table_footprint_m;
  /// What stands still in the cell (SF_body's depth check does not take it for a person).
  std::vector<Eigen::AlignedBox3d> static_boxes_m;
  Eigen::Vector2d table_view_tcp_xy_m = Eigen::Vector2d::Zero();
  double table_view_above_table_m = 0.0;
  Eigen::Vector2d table_view_look_at_xy_m = Eigen::Vector2d::Zero();
  Eigen::Vector3d watch_tcp_m = Eigen::Vector3d::Zero();
  /// Where find-hand looks for a receiver's hand when the body tracker sees none held out.
  double receiver_watch_z_m = 0.0;
  /// The lowest the tcp watches and tracks a hand from: below it, near the base with the tool
  /// at its home orientation, the elbow (J3) reaches its limit. A hand held lower is looked at
  /// from this height, below the image's centre.
  double lowest_track_tcp_z_m = 0.0;
  Eigen::Vector3d handover_waypoint_m = Eigen::Vector3d::Zero();
  double home_raise_m = 0.0;
  double lift_from_table_m = 0.0;
  Eigen::Vector3d reach_shoulder_m = Eigen::Vector3d::Zero();
  double reach_max_radius_m = 0.0;
};

struct Workcell {
  std::vector<ObjectInfo> objects;
  std::vector<PlaceInfo> places;
  WorkcellGeometry geometry;

  /// By id (digits) or name (case-insensitive).
  const ObjectInfo* findObject(std::string_view id_or_name) const;
  const PlaceInfo* findPlace(std::string_view id_or_name) const;
};

/// Reads objects.json and workcell.json from `dir` (default resourceDir()). Throws
/// std::runtime_error naming the file and the field on any problem (workcell.json strictly: a
/// missing or unknown field, a place or view out of the robot's reach).
Workcell loadWorkcell(const std::filesystem::path& dir);
Workcell loadWorkcell();

}  // namespace handover::task
