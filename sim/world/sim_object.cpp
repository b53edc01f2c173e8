#include "sim/world/sim_object.h"

#include <numbers>

#include "sim/render/renderer.h"
#include "sim/render/textures.h"

namespace handover::sim {
namespace {

BodySpec bodySpecFor(const ObjectSpec& spec) {
  BodySpec b;
  b.shape = spec.shape == ObjectShape::Cylinder ? MeshShape::Cylinder : MeshShape::Box;
  b.scale = spec.halfExtents();
  b.mass_kg = spec.mass_kg;
  b.friction = spec.friction;
  // A little rolling friction keeps cylinders from rolling forever on the table.
  b.rolling_friction = spec.shape == ObjectShape::Cylinder ? 0.002 : 0.0;
  return b;
}

}  // namespace

cv::Mat objectPrint(const ObjectSpec& spec) {
  if (spec.shape == ObjectShape::Cylinder) {
    return makeLabelPrint(spec.texture_seed, std::numbers::pi * spec.size_m.x(), spec.size_m.z(),
                          Renderer::kTextureSize);
  }
  return makeCartonPrint(spec.texture_seed, spec.size_m, Renderer::kTextureSize);
}

SimObject::SimObject(btDynamicsWorld& world, const ObjectSpec& spec,
                     const Eigen::Isometry3d& T_world_object)
    : spec_(spec), body_(std::make_unique<RigidBody>(world, bodySpecFor(spec), T_world_object)) {
  // A resting object costs its contact rows every step until Bullet lets it sleep (2 s below
  // these speeds); a held object never sleeps (the grip joins it to the always-awake palm, the
  // gripper to the arm) and any touch wakes a sleeping one.
  body_->bt().setSleepingThresholds(0.05, 0.1);
}

DrawItem SimObject::drawItem() const {
  Material m;
  m.albedo_rgb = texture_ >= 0 ? Eigen::Vector3f(1.0f, 1.0f, 1.0f) : spec_.colour_rgb;
  m.texture = texture_;
  m.specular = 0.15f;
  m.layout = TextureLayout::BoxNet;  // the box's print (objectPrint); cylinders ignore it
  return body_->drawItem(m);
}

}  // namespace handover::sim
