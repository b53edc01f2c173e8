#include "runner/episode.h"

#include <QJsonArray>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include "engine/control/arm_model.h"
#include "engine/control/gripper_model.h"
#include "engine/perception/vision_perception.h"
#include "engine/task/phase_geometry.h"
#include "engine/task/workcell.h"
#include "runner/vision_settings.h"
#include "sim/link/sim_robot_link.h"
#include "sim/link/truth_perception.h"
#include "sim/scenario/scenario.h"
#include "sim/world/scene_layout.h"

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
                                  "' (resources/workcell.json: table-spot, workspace, conveyor)");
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

Eigen::Vector3d trueGraspTarget(const sim::SimWorld& world, const task::Engine& engine) {
  // The grasp depth is horizontal, past the near face, also for a tool pitched down over the
  // giver's hand (which the engine reports as a raise, EpisodeResult::grasp_raise_m).
  Eigen::Vector3d approach = world.arm().T_world_tcp().linear().col(2);
  approach.z() = 0.0;
  approach.normalize();
  return sim::trueGraspCentre(world.taskObject(), approach) +
         approach * engine.gripper().grasp_depth_m +
         Eigen::Vector3d::UnitZ() * engine.telemetry().grasp_raise_m;
}

const char* perceptionModeName(PerceptionMode mode) {
  return mode == PerceptionMode::Vision ? "vision" : "truth";
}

bool EpisodeResult::matchesExpected() const {
  if (expected_outcome.empty())
    return true;
  return expected_outcome == "success" ? engine.success : engine.failure == expected_outcome;
}

struct EpisodeRun::Parts {
  explicit Parts(const EpisodeOptions& options) : o(options) {}
  EpisodeOptions o;
  sim::Scenario scenario;
  task::Workcell cell;
  task::TaskSpec spec;
  std::unique_ptr<sim::SimWorld> world;
  std::unique_ptr<sim::SimRobotLink> link;
  std::unique_ptr<perception::Perception> perception;
  const perception::VisionPerception* vision = nullptr;  ///< perception, when it is vision's
  std::unique_ptr<task::Engine> engine;
  EpisodeResult result;
  int steps_per_cycle = 1;
  double end_s = 0.0;
  std::string last_phase;
  /// HANDOVER_DEBUG_HUMAN=1: what the simulated person does, at each change, on stderr.
  bool debug_human = std::getenv("HANDOVER_DEBUG_HUMAN") != nullptr;
  std::string last_activity;
  bool last_holds = false;
  double held_object_force_n = 0.0;
  bool cancel_sent = false;
  bool started = false;
  bool finished = false;
};

EpisodeRun::EpisodeRun(const EpisodeOptions& o) : parts_(std::make_unique<Parts>(o)) {
  Parts& p = *parts_;
  try {
    p.scenario = sim::loadScenario(o.scenario);
  } catch (const sim::ScenarioError& e) {
    throw std::invalid_argument(std::string("--scenario: ") + e.what());
  }
  p.cell = task::loadWorkcell();
  p.spec = resolveTask(o, p.scenario, p.cell);
  // The human holds, or the table carries, the object the operator named.
  p.scenario.object = std::to_string(p.spec.object.id);

  const control::GripperModel gripper =
      control::loadGripperModel(control::defaultGripperModelPath());

  sim::SimWorldOptions world_options;
  world_options.seed = o.seed;
  p.world = std::make_unique<sim::SimWorld>(p.scenario, world_options);
  sim::SimLinkOptions link_options;
  link_options.render_frames = o.perception == PerceptionMode::Vision || o.render_frames;
  p.link = std::make_unique<sim::SimRobotLink>(*p.world, link_options);

  if (o.perception == PerceptionMode::Vision) {
    auto vision = std::make_unique<perception::VisionPerception>(vision::defaultObjectDbDir(),
                                                                 visionSettings(p.cell, gripper));
    p.vision = vision.get();
    p.perception = std::move(vision);
  } else {
    p.perception =
        std::make_unique<sim::TruthPerception>(*p.world, *p.link, p.world->seed() ^ 0x7a07ULL);
  }
  control::ArmModel model =
      control::loadArmModel(o.arm_model.empty() ? control::defaultArmModelPath() : o.arm_model);

  const task::EngineSettings& settings = o.settings;
  p.engine = std::make_unique<task::Engine>(*p.link, *p.perception, std::move(model), gripper,
                                            p.cell.geometry, settings);

  EpisodeResult& r = p.result;
  r.scenario = p.scenario.name;
  r.expected_outcome = p.scenario.expected_outcome;
  r.task = task::taskKindName(p.spec.kind);
  r.object = p.spec.object.name;
  r.place = p.spec.place.name;
  r.perception = perceptionModeName(o.perception);
  r.seed = p.world->seed();

  p.steps_per_cycle =
      std::max(1, static_cast<int>(std::lround(settings.control_period_s / p.world->dt_s())));
  p.end_s = o.max_duration_s.value_or(p.scenario.duration_s);
}

EpisodeRun::~EpisodeRun() = default;

task::Engine& EpisodeRun::engine() {
  return *parts_->engine;
}
const task::Engine& EpisodeRun::engine() const {
  return *parts_->engine;
}
RobotLink& EpisodeRun::link() {
  return *parts_->link;
}
perception::Perception& EpisodeRun::perception() {
  return *parts_->perception;
}
const perception::VisionPerception* EpisodeRun::visionPerception() const {
  return parts_->vision;
}
sim::SimWorld& EpisodeRun::world() {
  return *parts_->world;
}
double EpisodeRun::now_s() const {
  return parts_->world->time_s();
}
const task::TaskSpec& EpisodeRun::task() const {
  return parts_->spec;
}
const std::string& EpisodeRun::scenarioName() const {
  return parts_->scenario.name;
}

void EpisodeRun::start() {
  Parts& p = *parts_;
  // The controller has booted and its sensors read before the engine connects (the wrist
  // sensor is tared at start).
  while (p.world->time_s() < 0.2)
    p.link->step();
  p.engine->start(p.spec, p.link->now_s());
  p.started = true;
}

void EpisodeRun::emergencyStop() {
  parts_->engine->emergencyStop(parts_->link->now_s());
}

bool EpisodeRun::step() {
  Parts& p = *parts_;
  if (!p.started)
    start();
  if (p.engine->finished() || p.world->time_s() >= p.end_s)
    return false;
  sim::SimWorld& world = *p.world;
  for (int i = 0; i < p.steps_per_cycle; ++i)
    p.link->step();
  if (p.o.cancel_at_s && world.time_s() >= *p.o.cancel_at_s && !p.cancel_sent) {
    p.engine->cancel();
    p.cancel_sent = true;
  }
  if (p.o.time_engine) {
    const bool frame_due = p.link->frameWaiting();
    const auto t0 = std::chrono::steady_clock::now();
    p.engine->update(p.link->now_s());
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    (frame_due ? p.result.frame_cycle_us : p.result.engine_cycle_us).push_back(us);
  } else {
    p.engine->update(p.link->now_s());
  }
  const std::string phase = p.engine->phaseName();
  // At every close (a retry closes again): the last one is the grasp that held.
  if (phase == "close" && p.last_phase != "close") {
    // Truth: where the pads' centre is against where a centred grip goes, raised as much as
    // the engine chose to raise it after a blocked approach (the free band above a hand: the
    // grasp it aimed for, as 004's hand-to-target distance is to the target it servoed on).
    const Eigen::Isometry3d T_tcp = world.arm().T_world_tcp();
    const Eigen::Vector3d grasp = trueGraspTarget(world, *p.engine);
    p.result.final_error_m = (T_tcp.translation() - grasp).norm();
    if (getenv("HANDOVER_DEBUG_GRASP")) {
      const Eigen::Vector3d e = T_tcp.linear().transpose() * (T_tcp.translation() - grasp);
      std::fprintf(stderr, "grasp error in the tool frame: %.4f %.4f %.4f m\n", e.x(), e.y(),
                   e.z());
    }
  }
  p.last_phase = phase;
  if (p.debug_human) {
    const std::string activity(world.humanIntent().activity);
    const bool holds = world.human().held() != nullptr;
    if (activity != p.last_activity || holds != p.last_holds)
      std::fprintf(stderr, "human %.3f s %s%s (closure %.2f)\n", world.time_s(), activity.c_str(),
                   holds ? ", holds the object" : "", world.human().closure());
    p.last_activity = activity;
    p.last_holds = holds;
  }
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
        p.held_object_force_n = std::max(p.held_object_force_n, c.normal_force_n);
    }
  }
  return !p.engine->finished() && world.time_s() < p.end_s;
}

EpisodeResult EpisodeRun::finish() {
  Parts& p = *parts_;
  if (p.finished)
    throw std::logic_error("EpisodeRun::finish called twice");
  p.finished = true;
  sim::SimWorld& world = *p.world;
  EpisodeResult& result = p.result;
  result.engine = p.engine->outcome();
  if (!p.engine->finished()) {
    result.engine.finished = true;
    result.engine.success = false;
    const auto pending = p.engine->pendingFailure();
    result.engine.failure = pending ? pending->first : "timeout";
    result.engine.detail = pending ? pending->second + " (the scenario ended while backing away)"
                                   : "the scenario ended before the task did";
    result.engine.duration_s = world.time_s() - result.engine.started_s;
    p.link->protectiveStop();
  }
  // Let the world settle a little so that where the object ends up is where it stays.
  for (int i = 0; i < 300; ++i)
    p.link->step();
  result.sim_time_s = world.time_s();
  // What the robot puts on the person: contacts between a human part and the robot (the
  // object the human holds pressing its own body is not the robot's doing).
  // HANDOVER_DEBUG_CONTACTS=N prints the samples over N newtons (5 N if N is not a number > 0):
  // an object resting on a forearm is a newton or two.
  if (const char* debug = getenv("HANDOVER_DEBUG_CONTACTS")) {
    const double threshold_n = std::atof(debug) > 0.0 ? std::atof(debug) : 5.0;
    for (const auto& sample : world.contacts().humanContacts())
      if (sample.force_n > threshold_n)
        std::fprintf(stderr, "human contact %.3f s %s %s %.1f N\n", sample.t_s,
                     sample.human_part.c_str(), sample.other.c_str(), sample.force_n);
  }
  for (const auto& sample : world.contacts().humanContacts())
    if (sample.other == "robot")
      result.max_human_contact_force_n = std::max(result.max_human_contact_force_n, sample.force_n);
  result.max_human_contact_force_n =
      std::max(result.max_human_contact_force_n, p.held_object_force_n);
  result.object_with = whereIs(world);
  result.object_dropped = result.object_with == "floor";
  return result;
}

EpisodeResult runEpisode(const EpisodeOptions& o, const CycleObserver& observer) {
  EpisodeRun run(o);
  run.start();
  while (run.step())
    if (observer)
      observer(run.engine());
  if (observer)
    observer(run.engine());
  return run.finish();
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
  o["grasp_raise_m"] = e.grasp_raise_m;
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
