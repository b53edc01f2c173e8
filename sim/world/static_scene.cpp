#include "sim/world/static_scene.h"

#include "sim/physics/bullet_world.h"
#include "sim/world/scene_layout.h"

namespace handover::sim {
namespace {

constexpr double kTableHalfThickness = 0.02;
const Eigen::Vector3d kTableCentre(0.45, 0.68, kTableTopZ - kTableHalfThickness);
const Eigen::Vector3d kTableHalf(0.45, 0.30, kTableHalfThickness);
const Eigen::Vector3d kConveyorCentre(0.30, -0.65, kConveyorTopZ - 0.05);
const Eigen::Vector3d kConveyorHalf(0.55, 0.15, 0.05);

Eigen::Isometry3d at(const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = p;
  return T;
}

}  // namespace

StaticScene::StaticScene(btDynamicsWorld& world, ContactRecorder& contacts,
                         const std::optional<ObstacleParams>& obstacle)
    : world_(world), contacts_(contacts) {
  const Eigen::Vector3f wood(0.55f, 0.40f, 0.25f);
  const Eigen::Vector3f steel(0.45f, 0.47f, 0.50f);
  add("floor", MeshShape::Box, {4.0, 4.0, 0.05}, {0.5, 0.0, kFloorZ - 0.05}, {0.42f, 0.42f, 0.40f});
  add("wall", MeshShape::Box, {0.05, 3.0, 1.5}, {2.6, 0.0, kFloorZ + 1.5}, {0.80f, 0.80f, 0.76f});
  add("table", MeshShape::Box, kTableHalf, kTableCentre, {0.85f, 0.85f, 0.82f});
  const double leg_half = (kTableTopZ - 2 * kTableHalfThickness - kFloorZ) / 2;
  for (double dx : {-0.40, 0.40}) {
    for (double dy : {-0.25, 0.25}) {
      add("table_leg", MeshShape::Box, {0.025, 0.025, leg_half},
          {kTableCentre.x() + dx, kTableCentre.y() + dy, kFloorZ + leg_half}, wood);
    }
  }
  add("conveyor", MeshShape::Box, kConveyorHalf, kConveyorCentre, {0.12f, 0.12f, 0.13f});
  const double frame_half = (kConveyorCentre.z() - kConveyorHalf.z() - kFloorZ) / 2;
  add("conveyor_frame", MeshShape::Box, {kConveyorHalf.x(), 0.05, frame_half},
      {kConveyorCentre.x(), kConveyorCentre.y(), kFloorZ + frame_half}, steel);
  for (double side : {-1.0, 1.0}) {
    add("conveyor_rail", MeshShape::Box, {kConveyorHalf.x(), 0.01, 0.02},
        {kConveyorCentre.x(), kConveyorCentre.y() + side * (kConveyorHalf.y() + 0.01),
         kConveyorTopZ + 0.01},
        steel);
  }

  if (obstacle) {
    BodySpec spec;
    spec.shape = MeshShape::Box;
    spec.scale = obstacle->half_extents_m;
    spec.friction = 0.5;
    spec.collision_group = collision_group::kStatic;
    obstacle_ = std::make_unique<RigidBody>(world_, spec, at(obstacle->centre_world));
    obstacle_visible_ = obstacle->visible;
    contacts_.tag(&obstacle_->bt(), BodyTag{"obstacle", BodyOwner::Scene, -1});
  }
}

StaticScene::~StaticScene() {
  for (const Part& p : parts_)
    contacts_.untag(&p.body->bt());
  if (obstacle_)
    contacts_.untag(&obstacle_->bt());
}

void StaticScene::add(const char* name, MeshShape shape, const Eigen::Vector3d& scale,
                      const Eigen::Vector3d& centre_world, const Eigen::Vector3f& rgb) {
  BodySpec spec;
  spec.shape = shape;
  spec.scale = scale;
  spec.friction = 0.8;
  spec.collision_group = collision_group::kStatic;
  // Static bodies need not test against each other.
  spec.collision_mask = collision_group::kAll & ~collision_group::kStatic;
  parts_.push_back({std::make_unique<RigidBody>(world_, spec, at(centre_world)), rgb});
  contacts_.tag(&parts_.back().body->bt(), BodyTag{name, BodyOwner::Scene, -1});
}

void StaticScene::appendDrawItems(std::vector<DrawItem>& items) const {
  for (const Part& p : parts_) {
    Material m;
    m.albedo_rgb = p.rgb;
    items.push_back(p.body->drawItem(m));
  }
  // Place markers: flat coloured pads the operator recognises in the overview.
  const Eigen::Vector3f marker_rgb[] = {
      {0.90f, 0.75f, 0.10f}, {0.20f, 0.65f, 0.30f}, {0.85f, 0.35f, 0.10f}};
  int i = 0;
  for (const Place& place : places()) {
    DrawItem pad;
    pad.shape = MeshShape::Box;
    pad.T_world_body = at(place.position_world + Eigen::Vector3d(0, 0, 0.0015));
    pad.scale = {0.07, 0.07, 0.0015};
    pad.material.albedo_rgb = marker_rgb[i++ % 3];
    items.push_back(pad);
  }
  if (obstacle_) {
    // The obstacle of the scenario is glass-like: seen by no camera unless the file says so.
    DrawItem glass = obstacle_->drawItem(Material{{0.75f, 0.85f, 0.90f}, -1, 0.6f});
    glass.visible = obstacle_visible_;
    glass.visible_in_depth = obstacle_visible_;
    items.push_back(glass);
  }
}

}  // namespace handover::sim
