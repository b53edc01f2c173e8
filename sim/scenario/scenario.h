#pragma once
// A scenario: one named JSON file in resources/scenarios/ saying what the human does, under
// which light, with which object or target place, and what a careful robot should end with.
// The schema is documented by example in docs/scenarios.md.

#include <Eigen/Geometry>
#include <QJsonObject>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/scenario/behaviour_params.h"
#include "sim/scenario/human_geometry.h"
#include "sim/scenario/scenario_error.h"

namespace handover::sim {

enum class Task { ToHuman, FromHuman };

struct HumanParams {
  using Arm = sim::Arm;
  /// Stance on the floor. Default: 1.10 m in front of the robot, facing it (yaw 180°).
  Eigen::Isometry3d T_world_human = Eigen::Isometry3d::Identity();
  Eigen::Vector3f skin_rgb{0.87f, 0.67f, 0.55f};
  bool glove = false;  ///< A glove defeats the skin-colour segmentation of 000 §3A.
  Eigen::Vector3f glove_rgb{0.2f, 0.2f, 0.25f};
  Eigen::Vector3f shirt_rgb{0.25f, 0.35f, 0.55f};
  Arm active_arm = Arm::Right;
  double shoulder_height_m = human::kShoulderHeight_m;  ///< Short or tall: the whole body scales.
};

/// Something in the approach path no camera sees (a glass pane): only force finds it (SF_force).
struct ObstacleParams {
  Eigen::Vector3d centre_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();
  bool visible = false;  ///< false: neither colour nor depth camera sees it.
};

struct Scenario {
  std::string name;  ///< Equals the file's stem.
  std::string description;
  std::string source_file;  ///< The file it was read from.
  Task task = Task::FromHuman;
  /// Catalogue id or name: what the robot brings (to-human) or what the human holds (from-human).
  std::string object;
  std::string place;  ///< from-human only: a place ID or name of scene_layout.h.
  std::uint64_t seed = 0;
  double duration_s = 0.0;
  std::string lighting;      ///< "normal", "dark", "warm" or "cold" (the renderer's presets).
  double light_level = 1.0;  ///< The preset's brightness times this (0.3 dim … 1.6 bright).
  /// What a population generator drew, by factor (sim/scenario/population.h); empty for a
  /// hand-written scenario. Carried into the outcome so benchmarks can report per factor.
  std::map<std::string, std::string> factors;
  HumanParams human;
  BehaviourParams behaviour;
  std::optional<ObstacleParams> obstacle;
  std::optional<double> link_drop_at_s;  ///< The robot link stops answering at this time.
  std::string expected_outcome;          ///< "success" or a failure name of DESIGN.md.
};

/// A name ("sudden-jump") is looked up as resourceDir()/scenarios/<name>.json; anything with a
/// '/' or ending in ".json" is read as a path. Throws ScenarioError naming file and field.
Scenario loadScenario(std::string_view name_or_path);

/// The same checks on a document already read; `file` names it in errors (its stem must be the
/// scenario's name). The population generator validates its draws with this.
Scenario scenarioFromJson(const QJsonObject& document, const std::filesystem::path& file);

/// Stems of all resources/scenarios/*.json, sorted.
std::vector<std::string> scenarioNames();

std::string_view taskName(Task task);  ///< "to-human" / "from-human", as in the files.

}  // namespace handover::sim
