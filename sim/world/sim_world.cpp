#include "sim/world/sim_world.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/render/renderer.h"
#include "sim/render/textures.h"
#include "sim/world/scene_layout.h"

namespace handover::sim {
namespace {

LightingPreset lightingOf(const Scenario& scenario) {
  const auto preset = parseLightingPreset(scenario.lighting);
  if (!preset) {
    throw ScenarioError(scenario.source_file, "lighting",
                        "unknown lighting preset '" + scenario.lighting + "'");
  }
  return *preset;
}

std::vector<ObjectSpec> catalogFor(const Scenario& scenario, const std::filesystem::path& file) {
  std::vector<ObjectSpec> catalog = loadObjectCatalog(file);
  if (findObject(catalog, scenario.object) == nullptr) {
    throw ScenarioError(scenario.source_file, "object",
                        "no object '" + scenario.object + "' in " + file.string());
  }
  return catalog;
}

Eigen::Isometry3d standingOnTable(const ObjectSpec& spec, const Eigen::Vector2d& xy) {
  // Turned to face the robot's base, as someone setting the table for the robot would.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() =
      Eigen::AngleAxisd(std::atan2(xy.y(), xy.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(xy.x(), xy.y(), kTableTopZ + spec.size_m.z() / 2 + 1e-4);
  return T;
}

// Free spots on the table for objects, away from the place markers (scene_layout.cpp) and
// ≥ 0.25 m apart and from the person's arm: the broadphase pads every box by 5 cm, and objects
// whose padded boxes overlap share a simulation island, so one awake neighbour keeps them all
// awake (costing their contact rows every step).
const Eigen::Vector2d kTableSpots[] = {
    {0.62, 0.50}, {0.80, 0.75}, {0.50, 0.85}, {0.22, 0.86}, {0.08, 0.45}};

}  // namespace

SimWorld::SimWorld(const Scenario& scenario, const SimWorldOptions& options)
    : scenario_(scenario),
      seed_(options.seed.value_or(scenario.seed)),
      lighting_(lightingOf(scenario)),
      light_(scaled(lightingFor(lighting_), static_cast<float>(scenario.light_level))),
      catalog_(catalogFor(scenario, options.catalog_file)),
      physics_(options.physics),
      behaviour_(scenario, seed_),
      camera_period_s_(1.0 / options.camera_rate_hz) {
  if (!(options.camera_rate_hz > 0.0))
    throw std::invalid_argument("camera_rate_hz must be > 0");
  scene_ = std::make_unique<StaticScene>(physics_.dynamics(), contacts_, scenario_.obstacle);
  arm_ = std::make_unique<SimArm>(physics_, options.arm, Eigen::Isometry3d::Identity(), seed_);
  arm_->resetJointPositions(options.arm.home_q);
  const btMultiBody& mb = arm_->multiBody();
  for (int i = -1; i < mb.getNumLinks(); ++i) {
    const btCollisionObject* collider = i < 0 ? mb.getBaseCollider() : mb.getLink(i).m_collider;
    if (collider == nullptr)
      continue;
    const std::string_view part = arm_->partName(collider);
    contacts_.tag(collider,
                  BodyTag{std::string(part.empty() ? "arm" : part), BodyOwner::Robot, -1});
    if (part == "finger_left" || part == "finger_right")
      finger_colliders_.push_back(collider);
  }
  std::sort(finger_colliders_.begin(), finger_colliders_.end(),
            [&](const btCollisionObject* a, const btCollisionObject* b) {
              return arm_->partName(a) < arm_->partName(b);
            });

  human_ =
      std::make_unique<HumanBody>(physics_.dynamics(), contacts_, scenario_.human, options.human);
  placeObjects(options.table_objects);
}

SimWorld::~SimWorld() {
  human_.reset();  // releases its grip on an object before the objects go
  for (const auto& object : objects_)
    contacts_.untag(object->collider());
}

void SimWorld::placeObjects(int table_objects) {
  const ObjectSpec& task = *findObject(catalog_, scenario_.object);
  const bool on_table = scenario_.task == Task::ToHuman;
  std::size_t spot = 0;
  auto add = [&](const ObjectSpec& spec, const Eigen::Isometry3d& T) -> SimObject& {
    objects_.push_back(std::make_unique<SimObject>(physics_.dynamics(), spec, T));
    SimObject& object = *objects_.back();
    contacts_.tag(object.collider(), BodyTag{"object:" + std::to_string(spec.id) + ":" + spec.name,
                                             BodyOwner::Object, spec.id});
    object_ptrs_.push_back(&object);
    return object;
  };
  SimObject& task_object =
      add(task, on_table ? standingOnTable(task, kTableSpots[spot++])
                         : Eigen::Isometry3d(Eigen::Translation3d(0.8, 0.0, 0.8)));
  task_object_ = &task_object;
  if (on_table) {
    human_->placeHand(behaviour_.current());
  } else {
    human_->startHolding(task_object, behaviour_.current());
  }

  // Other objects on the table, the same ones for every seed so scenes stay comparable.
  int placed = 0;
  for (const ObjectSpec& spec : catalog_) {
    if (placed >= table_objects || spot >= std::size(kTableSpots))
      break;
    if (spec.id == task.id || spec.size_m.x() > 0.14 || spec.size_m.y() > 0.14)
      continue;
    add(spec, standingOnTable(spec, kTableSpots[spot++]));
    ++placed;
  }
}

void SimWorld::step() {
  const double dt = dt_s();
  HumanSenses senses = human_->senses(object_ptrs_, finger_colliders_);
  senses.robot_camera_faces_hand =
      hand_watch_.update(dt, arm_->T_world_camera().translation(), cameraFacesHand());
  const HumanIntent& intent = behaviour_.update(time_s() + dt, dt, senses);
  human_->applyIntent(intent, dt, object_ptrs_);
  arm_->preStep();
  physics_.step();
  arm_->postStep();
  contacts_.record(*physics_.dynamics().getDispatcher(), time_s(), dt);
  ++steps_;
}

bool SimWorld::cameraFacesHand() const {
  // The palm in the eye-in-hand camera's image and within the Kinect's depth range: where the
  // robot could see it (as a person sees the camera turned on her hand).
  static const CameraIntrinsics K = kinectIntrinsics();
  const KinectDepthParams range;
  const Eigen::Vector3d p = arm_->T_world_camera().inverse() * human_->T_world_palm().translation();
  return p.z() >= range.min_range_m && p.z() <= range.max_range_m && K.contains(K.project(p));
}

bool SimWorld::cameraFrameDue() const {
  // Counted in steps, not by comparing accumulated times, so the schedule is exact: frame k is
  // due at the first step at or after k camera periods.
  const double dt = dt_s();
  const auto frame_of = [&](long step) {
    return static_cast<long>(std::floor(step * dt / camera_period_s_ + 1e-9));
  };
  return steps_ == 0 || frame_of(steps_) != frame_of(steps_ - 1);
}

void SimWorld::stepFor(double seconds) {
  const auto steps = static_cast<long>(std::llround(seconds / dt_s()));
  for (long i = 0; i < steps; ++i)
    step();
}

Renderer& SimWorld::renderer() {
  if (!renderer_) {
    renderer_ = std::make_unique<Renderer>(640, 480);
    depth_model_.emplace(seed_ ^ 0x6b696e656374ULL);  // "kinect"
    rgb_noise_.emplace(seed_ ^ 0x726762ULL);          // "rgb"
    face_texture_ = renderer_->addTexture(makeFaceTexture(scenario_.human.skin_rgb));
    for (const auto& object : objects_) {
      if (object->spec().textured) {
        object->setTexture(renderer_->addTexture(objectPrint(object->spec())));
      }
    }
  }
  return *renderer_;
}

void SimWorld::collectDrawItems(std::vector<DrawItem>& items) const {
  scene_->appendDrawItems(items);
  if (robot_visible_)
    arm_->appendDrawItems(items);
  for (const auto& object : objects_) {
    items.push_back(object->drawItem());
    items.back().label =
        object.get() == task_object_ ? SceneLabel::TaskObject : SceneLabel::OtherObject;
  }
  human_->appendDrawItems(items, face_texture_);
}

void SimWorld::render(const CameraIntrinsics& K, const Eigen::Isometry3d& T_world_camera,
                      RgbdFrame& frame, cv::Mat& depth_out) {
  Renderer& r = renderer();
  draw_items_.clear();
  collectDrawItems(draw_items_);
  frame.stamp_s = time_s();
  frame.intrinsics = K;
  frame.T_world_camera = T_world_camera;
  r.render(draw_items_, K, T_world_camera, light_, frame.bgr, depth_out);
}

void SimWorld::render(const CameraIntrinsics& K, const Eigen::Isometry3d& T_world_camera,
                      RgbdFrame& frame) {
  render(K, T_world_camera, frame, frame.depth_m);
}

void SimWorld::renderEyeInHandIdeal(RgbdFrame& frame) {
  render(kinectIntrinsics(), arm_->T_world_camera(), frame);
}

void SimWorld::renderFrom(const Eigen::Isometry3d& T_world_camera, RgbdFrame& frame) {
  render(kinectIntrinsics(), T_world_camera, frame);
}

void SimWorld::renderEyeInHand(RgbdFrame& frame) {
  // The ideal depth goes to a buffer of our own; the sensor models turn it and the colour
  // image into a Kinect's (depth noise, holes, range gate) in the caller's frame.
  render(kinectIntrinsics(), arm_->T_world_camera(), frame, ideal_depth_);
  depth_model_->apply(ideal_depth_, frame.depth_m, frame_index_);
  rgb_noise_->apply(frame.bgr, frame_index_);
  ++frame_index_;
}

void SimWorld::renderSensedFrom(const Eigen::Isometry3d& T_world_camera, RgbdFrame& frame) {
  render(kinectIntrinsics(), T_world_camera, frame, ideal_depth_);
  depth_model_->apply(ideal_depth_, frame.depth_m, frame_index_);
  rgb_noise_->apply(frame.bgr, frame_index_);
  ++frame_index_;
}

void SimWorld::renderLabels(const CameraIntrinsics& K, const Eigen::Isometry3d& T_world_camera,
                            cv::Mat& labels, cv::Mat* ideal_depth_m) {
  // A pixel shows label L where the scene's nearest surface is one of L's: render the whole
  // scene's depth, then each label's items alone, and keep the pixels whose depths agree.
  Renderer& r = renderer();
  draw_items_.clear();
  collectDrawItems(draw_items_);
  const Lighting& light = light_;
  cv::Mat& full_depth = ideal_depth_m != nullptr ? *ideal_depth_m : label_full_depth_;
  r.render(draw_items_, K, T_world_camera, light, label_bgr_, full_depth);
  labels.create(K.height, K.width, CV_8UC1);
  labels.setTo(static_cast<int>(SceneLabel::Background));
  for (int l = 1; l < kSceneLabelCount; ++l) {
    label_items_.clear();
    for (const DrawItem& item : draw_items_) {
      if (static_cast<int>(item.label) == l && item.visible_in_depth)
        label_items_.push_back(item);
    }
    if (label_items_.empty())
      continue;
    r.render(label_items_, K, T_world_camera, light, label_bgr_, label_depth_);
    for (int v = 0; v < K.height; ++v) {
      const float* full = full_depth.ptr<float>(v);
      const float* own = label_depth_.ptr<float>(v);
      unsigned char* out = labels.ptr<unsigned char>(v);
      for (int u = 0; u < K.width; ++u) {
        if (own[u] > 0.0f && std::abs(own[u] - full[u]) <= 1e-4f * full[u])
          out[u] = static_cast<unsigned char>(l);
      }
    }
  }
}

Eigen::Isometry3d SimWorld::T_world_overview() {
  // Behind and to the right of the robot, high, looking at the handover zone.
  return opticalLookAt({-0.55, -1.35, 1.35}, {0.70, 0.10, 0.55});
}

void SimWorld::renderOverview(RgbdFrame& frame) {
  render(kinectIntrinsics(), T_world_overview(), frame);
}

}  // namespace handover::sim
