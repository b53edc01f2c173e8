#include "runner/episode.h"

#include <QJsonArray>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include "engine/control/arm_model.h"
#include "engine/task/workcell.h"
#include "sim/link/sim_robot_link.h"
#include "sim/link/truth_perception.h"
#include "sim/scenario/scenario.h"
#include "sim/world/scene_layout.h"
#ifdef HANDOVER_HAVE_VISION_PERCEPTION
#include "engine/perception/vision_perception.h"
#endif

namespace handover::runner {
namespace {

task::TaskSpec resolveTask(const EpisodeOptions& o, const sim::Scenario& scenario,
                           const task::Workcell& cell) {
  task::TaskSpec spec;
  const std::string kind = o.task.value_or(std::string(sim::taskName(scenario.task)));
  if (kind == "to-human")
    spec.kind = task::TaskKind::ToHuman;
  else if (kind == "from-human")
    spec.kind = task::TaskKind::FromHuman;
  else
    throw std::invalid_argument("--task: '" + kind + "' is neither to-human nor from-human");
  const std::string object = o.object.value_or(scenario.object);
  const task::ObjectInfo* info = cell.findObject(object);
  if (!info)
    throw std::invalid_argument("--object: no object '" + object +
                                "' in the object database (resources/objects.json)");
  spec.object = *info;
  if (spec.kind == task::TaskKind::FromHuman) {
    const std::string place = o.place.value_or(scenario.place.empty() ? "1" : scenario.place);
    const task::PlaceInfo* p = cell.findPlace(place);
    if (!p)
      throw std::invalid_argument("--place: no place '" + place +
                                  "' (resources/places.json: table-spot, workspace, conveyor)");
    spec.place = *p;
  }
  return spec;
}

/// Where the object is at the end, by the truth.
std::string whereIs(const sim::SimWorld& world) {
  const sim::SimObject& object = world.taskObject();
  if (world.human().held() == &object)
    return "human";
  const Eigen::Vector3d p = object.T_world_object().translation();
  const double tcp_distance = (world.arm().T_world_tcp().translation() - p).norm();
  if (world.arm().gripperWidth() < object.spec().size_m.minCoeff() + 0.01 && tcp_distance < 0.25)
    return "robot";
  if (p.z() < sim::kFloorZ + 0.3)
    return "floor";
  for (const sim::Place& place : sim::places())
    if ((p.head<2>() - place.position_world.head<2>()).norm() < 0.12 &&
        std::abs(p.z() - place.position_world.z()) < 0.3)
      return "place";
  if (p.z() > sim::kTableTopZ - 0.02 && p.z() < sim::kTableTopZ + 0.3)
    return "table";
  return "elsewhere";
}

}  // namespace

const char* perceptionModeName(PerceptionMode mode) {
  return mode == PerceptionMode::Vision ? "vision" : "truth";
}

bool EpisodeResult::matchesExpected() const {
  if (expected_outcome.empty())
    return true;
  return expected_outcome == "success" ? engine.success : engine.failure == expected_outcome;
}

EpisodeResult runEpisode(const EpisodeOptions& o, const CycleObserver& observer) {
  sim::Scenario scenario;
  try {
    scenario = sim::loadScenario(o.scenario);
  } catch (const sim::ScenarioError& e) {
    throw std::invalid_argument(std::string("--scenario: ") + e.what());
  }
  const task::Workcell cell = task::loadWorkcell();
  const task::TaskSpec spec = resolveTask(o, scenario, cell);
  // The human holds, or the table carries, the object the operator named.
  scenario.object = std::to_string(spec.object.id);

  sim::SimWorldOptions world_options;
  world_options.seed = o.seed;
  sim::SimWorld world(scenario, world_options);
  sim::SimLinkOptions link_options;
  link_options.render_frames = o.perception == PerceptionMode::Vision;
  sim::SimRobotLink link(world, link_options);

  std::unique_ptr<perception::Perception> perception;
  if (o.perception == PerceptionMode::Vision) {
#ifdef HANDOVER_HAVE_VISION_PERCEPTION
    perception = std::make_unique<perception::VisionPerception>();
#else
    throw std::invalid_argument("--perception vision: this build has no vision perception");
#endif
  } else {
    perception = std::make_unique<sim::TruthPerception>(world, world.seed() ^ 0x7a07ULL);
  }
  control::ArmModel model =
      control::loadArmModel(o.arm_model.empty() ? control::defaultArmModelPath() : o.arm_model);

  task::EngineSettings settings = o.settings;
  settings.table_top_z_m = cell.table_top_z_m;
  task::Engine engine(link, *perception, std::move(model), settings);

  EpisodeResult result;
  result.scenario = scenario.name;
  result.expected_outcome = scenario.expected_outcome;
  result.task = task::taskKindName(spec.kind);
  result.object = spec.object.name;
  result.place = spec.place.name;
  result.perception = perceptionModeName(o.perception);
  result.seed = world.seed();

  const int steps_per_cycle =
      std::max(1, static_cast<int>(std::lround(settings.control_period_s / world.dt_s())));
  const double end_s = o.max_duration_s.value_or(scenario.duration_s);
  // The controller has booted and its sensors read before the engine connects (the wrist
  // sensor is tared at start).
  while (world.time_s() < 0.2)
    link.step();
  engine.start(spec, link.now_s());
  std::string last_phase;
  double held_object_force_n = 0.0;
  bool cancel_sent = false;
  while (!engine.finished() && world.time_s() < end_s) {
    for (int i = 0; i < steps_per_cycle; ++i)
      link.step();
    if (o.cancel_at_s && world.time_s() >= *o.cancel_at_s && !cancel_sent) {
      engine.cancel();
      cancel_sent = true;
    }
    if (o.time_engine) {
      const bool frame_due = link.frameWaiting();
      const auto t0 = std::chrono::steady_clock::now();
      engine.update(link.now_s());
      const double us =
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
      (frame_due ? result.frame_cycle_us : result.engine_cycle_us).push_back(us);
    } else {
      engine.update(link.now_s());
    }
    const std::string phase = engine.phaseName();
    // At every close (a retry closes again): the last one is the grasp that held.
    if (phase == "close" && last_phase != "close") {
      // Truth: where the pads' centre is against where a centred grip goes.
      const sim::SimObject& object = world.taskObject();
      const Eigen::Isometry3d T_tcp = world.arm().T_world_tcp();
      const Eigen::Vector3d approach = T_tcp.linear().col(2);
      const Eigen::Vector3d grasp = sim::trueGraspCentre(object, approach) + approach * 0.02;
      result.final_error_m = (T_tcp.translation() - grasp).norm();
      if (getenv("HANDOVER_DEBUG_GRASP")) {
        const Eigen::Vector3d e = T_tcp.linear().transpose() * (T_tcp.translation() - grasp);
        std::fprintf(stderr, "grasp error in the tool frame: %.4f %.4f %.4f m\n", e.x(), e.y(), e.z());
      }
    }
    last_phase = phase;
    // The robot also pushes on the person through what it grips (not when the person knocks
    // the object it holds against itself).
    const bool robot_grips = world.arm().gripperForce() > 2.0 &&
                             world.arm().gripperWidth() < world.arm().params().gripper.grip_width_m;
    if (robot_grips) {
      for (const sim::Contact& c : world.contacts().current()) {
        const bool a_human = c.a->owner == sim::BodyOwner::Human;
        const bool b_human = c.b->owner == sim::BodyOwner::Human;
        const sim::BodyTag* other = a_human ? c.b : c.a;
        if (a_human != b_human && other->owner == sim::BodyOwner::Object &&
            other->object_id == world.taskObject().spec().id)
          held_object_force_n = std::max(held_object_force_n, c.normal_force_n);
      }
    }
    if (observer)
      observer(engine);
  }
  result.engine = engine.outcome();
  if (!engine.finished()) {
    result.engine.finished = true;
    result.engine.success = false;
    const auto pending = engine.pendingFailure();
    result.engine.failure = pending ? pending->first : "timeout";
    result.engine.detail = pending ? pending->second + " (the scenario ended while backing away)"
                                   : "the scenario ended before the task did";
    result.engine.duration_s = world.time_s() - result.engine.started_s;
    link.protectiveStop();
  }
  // Let the world settle a little so that where the object ends up is where it stays.
  for (int i = 0; i < 300; ++i)
    link.step();
  result.sim_time_s = world.time_s();
  // What the robot puts on the person: contacts between a human part and the robot (the
  // object the human holds pressing its own body is not the robot's doing).
  for (const auto& sample : world.contacts().humanContacts())
    if (sample.other == "robot")
      result.max_human_contact_force_n = std::max(result.max_human_contact_force_n, sample.force_n);
  result.max_human_contact_force_n =
      std::max(result.max_human_contact_force_n, held_object_force_n);
  result.object_with = whereIs(world);
  result.object_dropped = result.object_with == "floor";
  return result;
}

QJsonObject outcomeJson(const EpisodeResult& r) {
  const task::EngineOutcome& e = r.engine;
  QJsonObject o;
  o["scenario"] = QString::fromStdString(r.scenario);
  o["seed"] = static_cast<qint64>(r.seed);
  o["task"] = QString::fromStdString(r.task);
  o["object"] = QString::fromStdString(r.object);
  if (!r.place.empty())
    o["place"] = QString::fromStdString(r.place);
  o["perception"] = QString::fromStdString(r.perception);
  o["success"] = e.success;
  o["failure"] = e.failure.empty() ? QJsonValue() : QJsonValue(QString::fromStdString(e.failure));
  o["detail"] = QString::fromStdString(e.detail);
  o["expected_outcome"] = QString::fromStdString(r.expected_outcome);
  o["matches_expected"] = r.matchesExpected();
  o["duration_s"] = e.duration_s;
  QJsonArray phases;
  for (const auto& [name, seconds] : e.phase_durations_s)
    phases.append(QJsonObject{{"phase", QString::fromStdString(name)}, {"duration_s", seconds}});
  o["phase_durations"] = phases;
  o["final_error_m"] = r.final_error_m ? QJsonValue(*r.final_error_m) : QJsonValue();
  o["engine_grasp_error_m"] = e.grasp_error_m ? QJsonValue(*e.grasp_error_m) : QJsonValue();
  o["max_wrist_force_n"] = e.max_wrist_force_n;
  o["max_human_contact_force_n"] = r.max_human_contact_force_n;
  o["min_body_distance_m"] =
      e.min_body_distance_m ? QJsonValue(*e.min_body_distance_m) : QJsonValue();
  o["safety_stops"] = e.safety_stops;
  QJsonArray said;
  for (const std::string& a : e.announcements)
    said.append(QString::fromStdString(a));
  o["announcements"] = said;
  o["object_with"] = QString::fromStdString(r.object_with);
  o["object_dropped"] = r.object_dropped;
  return o;
}

}  // namespace handover::runner
