#include "sim/scenario/human_behaviour.h"

#include "sim/scenario/hand_layers.h"
#include "sim/scenario/object_catalog.h"
#include "sim/scenario/pointing_layer.h"
#include "sim/scenario/posture_layers.h"

namespace handover::sim {

namespace {

// Independent random streams per consumer, so adding a behaviour never reshuffles another's.
constexpr std::uint64_t kWanderStream = 1;
constexpr std::uint64_t kTremorStream = 2;
constexpr std::uint64_t kPointStream = 3;

constexpr double kHeadYawRate_radps = 1.5;  // an unhurried head turn

/// Catalogue id of what the human points at: the point block's object, else the scenario's.
int pointedObjectId(const Scenario& scenario) {
  const std::string& name =
      scenario.behaviour.point->object.empty() ? scenario.object : scenario.behaviour.point->object;
  // Kept alive while `spec` points into it (a temporary catalogue died under the pointer).
  const std::vector<ObjectSpec> catalog = loadObjectCatalog();
  const ObjectSpec* spec = findObject(catalog, name);
  if (spec == nullptr)
    throw ScenarioError(scenario.source_file, "behaviour.point.object",
                        "no object '" + name + "' in the catalogue");
  return spec->id;
}

/// Layer order matters: where the hand goes first (base, then modifiers), the hand's own
/// doing last, so e.g. a giver who let go can withdraw from wherever the hand was.
std::vector<std::unique_ptr<HumanLayer>> buildLayers(const Scenario& scenario, Arm arm,
                                                     std::uint64_t seed) {
  const BehaviourParams& b = scenario.behaviour;
  std::vector<std::unique_ptr<HumanLayer>> layers;
  layers.push_back(std::make_unique<HoldOutLayer>(b.hold_out));
  if (b.wander)
    layers.push_back(std::make_unique<WanderLayer>(*b.wander, Rng(seed, kWanderStream)));
  if (b.jump)
    layers.push_back(std::make_unique<JumpLayer>(*b.jump));
  if (b.distracted)
    layers.push_back(std::make_unique<DistractedLayer>(*b.distracted));
  if (b.hidden)
    layers.push_back(std::make_unique<HiddenLayer>(*b.hidden, arm));
  if (b.lean)
    layers.push_back(std::make_unique<LeanLayer>(*b.lean));
  if (b.drive)
    layers.push_back(std::make_unique<DriveLayer>(*b.drive));
  if (b.give)
    layers.push_back(std::make_unique<GiveLayer>(*b.give, arm));
  if (b.receive)
    layers.push_back(std::make_unique<ReceiveLayer>(*b.receive));
  if (b.point) {
    // Last: while it points, the hand is the gesture's (the open palm comes after).
    layers.push_back(
        std::make_unique<PointLayer>(*b.point, pointedObjectId(scenario), Rng(seed, kPointStream)));
  }
  return layers;
}

}  // namespace

HumanBehaviour::HumanBehaviour(const Scenario& scenario, std::uint64_t seed)
    : arm_(scenario.human.active_arm),
      shoulder_height_m_(scenario.human.shoulder_height_m),
      hold_palm_(scenario.behaviour.hold_out.palm_human),
      grip_threshold_n_(scenario.behaviour.give ? scenario.behaviour.give->grip_threshold_n
                                                : GiveParams{}.grip_threshold_n),
      layers_(buildLayers(scenario, arm_, seed)),
      palm_(hold_palm_),
      head_yaw_(0.0, kHeadYawRate_radps),
      closure_(scenario.behaviour.give ? 1.0 : 0.0, 1.0 / human::kFingerMotionTime_s),
      tremor_(scenario.behaviour.hold_out.tremor_m, Rng(seed, kTremorStream).next()) {
  current_.palm_target_human = hold_palm_;
  current_.closure = closure_.value();
  current_.grip = scenario.behaviour.give.has_value();
  current_.R_human_palm = scenario.behaviour.give ? human::palmMedial(arm_) : human::palmUp();
  if (const auto& point = scenario.behaviour.point; point && point->at_s <= 0.0) {
    // Already pointing at t = 0, so the world shows the gesture (and looks for the object)
    // from the first step.
    current_.pointing = true;
    current_.point_object_id = pointedObjectId(scenario);
  }
}

HumanBehaviour::~HumanBehaviour() = default;
HumanBehaviour::HumanBehaviour(HumanBehaviour&&) noexcept = default;
HumanBehaviour& HumanBehaviour::operator=(HumanBehaviour&&) noexcept = default;

void HumanBehaviour::senseGrip(double t_s, const HumanSenses& s) {
  // Hysteresis: felt above the threshold, lost below half of it, so force noise near the
  // threshold does not restart the giver's release countdown.
  if (!grip_felt_since_s_) {
    if (s.robot_grips_held_object && s.robot_grip_force_n >= grip_threshold_n_) {
      grip_felt_since_s_ = t_s;
    }
  } else if (!s.robot_grips_held_object || s.robot_grip_force_n < 0.5 * grip_threshold_n_) {
    grip_felt_since_s_.reset();
  }
}

HumanIntent HumanBehaviour::update(double t_s, double dt_s, const HumanSenses& senses) {
  senseGrip(t_s, senses);
  HumanStep step;
  step.t_s = t_s;
  step.dt_s = dt_s;
  step.senses = &senses;
  step.arm = arm_;
  step.shoulder_height_m = shoulder_height_m_;
  step.hold_palm_human = hold_palm_;
  step.palm_now_human = palm_.position();
  step.robot_grip_felt_since_s = grip_felt_since_s_;
  step.intent.R_human_palm = current_.R_human_palm;
  for (const auto& layer : layers_)
    layer->update(step);

  HumanIntent intent = step.intent;
  const double lean = intent.torso_lean_m;
  bool goal_clamped = false;
  const Eigen::Vector3d goal =
      human::clampToReach(step.palm_goal_human, arm_, shoulder_height_m_, lean, &goal_clamped);
  palm_.step(goal, step.max_speed_mps, dt_s);
  // Tremor on top of the smooth motion; clamp again so even the tremor stays within reach.
  bool palm_clamped = false;
  intent.palm_target_human = human::clampToReach(palm_.position() + tremor_.at(t_s), arm_,
                                                 shoulder_height_m_, lean, &palm_clamped);
  intent.reach_clamped = goal_clamped || palm_clamped;
  intent.head_yaw_rad = head_yaw_.step(step.head_yaw_goal_rad, dt_s);
  intent.closure = closure_.step(step.closure_goal, dt_s);
  current_ = intent;
  return intent;
}

}  // namespace handover::sim
