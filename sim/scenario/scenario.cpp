#include "sim/scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "engine/resources.h"
#include "sim/scenario/behaviour_json.h"
#include "sim/scenario/object_catalog.h"
#include "sim/scenario/strict_json.h"
#include "sim/world/scene_layout.h"

namespace handover::sim {

namespace {

using json::Node;
using json::Range;

constexpr int kFormat = 1;

bool isLowerDashName(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
  });
}

HumanParams parseHuman(Node& n) {
  HumanParams h;
  // Default stance: 1.10 m in front of the robot, facing it.
  Eigen::Vector2d xy{1.10, 0.0};
  double yaw_deg = 180.0;
  if (auto s = n.optionalObject("stance")) {
    const std::vector<double> p = s->numbers("position_m", 2, Range::between(-3.0, 3.0));
    xy = {p[0], p[1]};
    // Nearer than 0.7 m the human would stand inside the arm's base; beyond 2.5 m out of reach.
    if (xy.norm() < 0.7 || xy.norm() > 2.5) {
      s->failExpected("position_m", "a floor position 0.7 … 2.5 m from the robot base");
    }
    yaw_deg = s->number("yaw_deg", Range::between(-360.0, 360.0), yaw_deg);
    s->finish();
  }
  h.T_world_human = Eigen::Translation3d(xy.x(), xy.y(), human::kFloorZ_m) *
                    Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ());
  h.active_arm = n.choice<Arm>("arm", {{"right", Arm::Right}, {"left", Arm::Left}}, Arm::Right);
  h.shoulder_height_m = n.number(
      "shoulder_height_m", Range::between(human::kMinShoulderHeight_m, human::kMaxShoulderHeight_m),
      human::kShoulderHeight_m);
  h.skin_rgb = n.colour("skin_rgb", h.skin_rgb);
  h.shirt_rgb = n.colour("shirt_rgb", h.shirt_rgb);
  if (n.has("glove_rgb")) {
    h.glove = true;
    h.glove_rgb = n.colour("glove_rgb");
  }
  n.finish();
  return h;
}

ObstacleParams parseObstacle(Node& n) {
  ObstacleParams o;
  o.centre_world = n.vector3("centre_m", Range::between(-3.0, 3.0));
  o.half_extents_m = n.vector3("half_extents_m", Range::between(0.001, 1.0));
  o.visible = n.boolean("visible", o.visible);
  n.finish();
  return o;
}

/// An obstacle that swallows the held-out hand would make the scenario meaningless.
void requireHandOutsideObstacle(Node& root, const Scenario& s) {
  const Eigen::Vector3d palm_world = s.human.T_world_human * s.behaviour.hold_out.palm_human;
  const Eigen::Vector3d local = (palm_world - s.obstacle->centre_world).cwiseAbs();
  const Eigen::Vector3d margin = s.obstacle->half_extents_m.array() + 0.05;
  if ((local.array() < margin.array()).all()) {
    root.fail("obstacle", "encloses (or is within 5 cm of) the held-out palm");
  }
}

std::filesystem::path resolve(std::string_view name_or_path) {
  const std::string s(name_or_path);
  const bool is_path = s.find('/') != std::string::npos ||
                       (s.size() >= 5 && s.compare(s.size() - 5, 5, ".json") == 0);
  if (is_path)
    return s;
  const std::filesystem::path file = resourceDir() / "scenarios" / (s + ".json");
  if (!std::filesystem::exists(file)) {
    std::string known;
    for (const std::string& n : scenarioNames())
      known += (known.empty() ? "" : ", ") + n;
    throw ScenarioError(file.string(), "", "no scenario named '" + s + "' (known: " + known + ")");
  }
  return file;
}

}  // namespace

std::string_view taskName(Task task) {
  return task == Task::ToHuman ? "to-human" : "from-human";
}

Scenario loadScenario(std::string_view name_or_path) {
  const std::filesystem::path file = resolve(name_or_path);
  return scenarioFromJson(json::readDocument(file), file);
}

Scenario scenarioFromJson(const QJsonObject& document, const std::filesystem::path& file) {
  Node root(document, file.string(), "");
  Scenario s;
  s.source_file = file.string();
  if (root.integer("format", 0, 1000) != kFormat) {
    root.failExpected("format", "1 (the only format this build reads)");
  }
  s.name = root.string("name");
  if (s.name != file.stem().string()) {
    root.failExpected("name", "the file's name \"" + file.stem().string() + "\"");
  }
  if (!isLowerDashName(s.name))
    root.failExpected("name", "a lower-case-dashes name");
  s.description = root.string("description");
  s.task =
      root.choice<Task>("task", {{"to-human", Task::ToHuman}, {"from-human", Task::FromHuman}});
  s.object = root.string("object");
  const std::vector<ObjectSpec> catalog = loadObjectCatalog();
  if (findObject(catalog, s.object) == nullptr) {
    root.failExpected("object", "an id or name from " + (resourceDir() / "objects.json").string());
  }
  if (s.task == Task::FromHuman) {
    s.place = root.string("place");
    if (findPlace(s.place) == nullptr) {
      root.failExpected("place", "a place ID or name: 1 table-spot, 2 workspace, 3 conveyor");
    }
  } else if (root.has("place")) {
    root.fail("place", "only for task from-human (where the robot puts the object)");
  }
  s.seed = root.unsignedInteger("seed", UINT64_MAX);
  // An hour is far beyond any handover; it catches a duration typed in milliseconds.
  s.duration_s = root.number("duration_s", Range{0.0, 3600.0, true});
  s.lighting = root.choice<std::string>(
      "lighting", {{"normal", "normal"}, {"dark", "dark"}, {"warm", "warm"}, {"cold", "cold"}});
  // Below 0.2 the normal preset is darker than "dark" means; above 2 white saturates.
  s.light_level = root.number("light_level", Range::between(0.2, 2.0), s.light_level);
  Node human = root.object("human");
  s.human = parseHuman(human);
  Node behaviour = root.object("behaviour");
  s.behaviour = parseBehaviour(behaviour, s.task, {s.human.active_arm, s.human.shoulder_height_m},
                               s.duration_s);
  if (auto o = root.optionalObject("obstacle")) {
    s.obstacle = parseObstacle(*o);
    requireHandOutsideObstacle(root, s);
  }
  if (root.has("link_drop_at_s")) {
    s.link_drop_at_s = root.number("link_drop_at_s", Range{0.0, s.duration_s, true});
    if (*s.link_drop_at_s >= s.duration_s) {
      root.failExpected("link_drop_at_s", "a time before the end of the episode (duration_s)");
    }
  }
  s.expected_outcome =
      root.choice<std::string>("expected_outcome", {{"success", "success"},
                                                    {"timeout", "timeout"},
                                                    {"dropped", "dropped"},
                                                    {"not_graspable", "not_graspable"},
                                                    {"not_found", "not_found"},
                                                    {"safety_body", "safety_body"},
                                                    {"safety_hand", "safety_hand"},
                                                    {"safety_force", "safety_force"},
                                                    {"vision_lost", "vision_lost"},
                                                    {"link_lost", "link_lost"},
                                                    {"cancelled", "cancelled"}});
  if (auto p = root.optionalObject("population")) {
    // Where a drawn scenario came from: enough to draw it again and to report per factor.
    p->unsignedInteger("seed", UINT64_MAX);
    p->unsignedInteger("index", UINT64_MAX);
    s.factors = p->stringMap("factors");
    p->finish();
  }
  root.finish();
  return s;
}

std::vector<std::string> scenarioNames() {
  std::vector<std::string> names;
  const std::filesystem::path dir = resourceDir() / "scenarios";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json") {
      names.push_back(entry.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace handover::sim
