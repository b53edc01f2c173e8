#pragma once
// What the operator asked for: the task, and the object (to the human) or target place (from
// the human), resolved against the engine's own workcell description (workcell.h).

#include <Eigen/Core>
#include <string>

namespace handover::task {

enum class TaskKind { ToHuman, FromHuman };

/// An object of the object database (resources/objects.json) as the engine knows it.
struct ObjectInfo {
  int id = -1;
  std::string name;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  ///< Box x,y,z; a cylinder's diameter twice.
  double mass_kg = 0.0;
  bool textured = false;      ///< SIFT can find it on a surface (000 §3A).
  std::string shape = "box";  ///< "box" or "cylinder" (objects.json), for the console's swatch.
  Eigen::Vector3d colour_rgb = Eigen::Vector3d::Constant(0.5);  ///< 0–1, objects.json colour_rgb.
};

/// A place the robot can put an object down (from-human's target).
struct PlaceInfo {
  int id = -1;
  std::string name;
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();  ///< Centre of the spot on the surface.
  std::string description;  ///< workcell.json's, for the operator (may be empty).
};

struct TaskSpec {
  TaskKind kind = TaskKind::FromHuman;
  ObjectInfo object;  ///< To-human: what to bring. From-human: what the human is expected to hold.
  PlaceInfo place;    ///< From-human: where to put it.
};

const char* taskKindName(TaskKind kind);  ///< "to-human" / "from-human".

}  // namespace handover::task
