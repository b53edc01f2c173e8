#include "sim/physics/bullet_world.h"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <LinearMath/btDefaultMotionState.h>

#include <algorithm>

#include "sim/physics/bt_convert.h"

namespace handover::sim {

namespace {

// Bullet keeps the collision margin inside box and cylinder surfaces; a margin larger than a
// fifth of the smallest dimension would distort thin parts, so shrink it for them.
void fitMargin(btCollisionShape& shape, double smallest_half_extent_m) {
  shape.setMargin(std::min(0.004, 0.2 * smallest_half_extent_m));
}

}  // namespace

BulletWorld::BulletWorld(const PhysicsSettings& settings)
    : settings_(settings),
      collision_config_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(collision_config_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btMultiBodyConstraintSolver>()),
      world_(std::make_unique<btMultiBodyDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                        solver_.get(), collision_config_.get())) {
  setSettings(settings);
  btContactSolverInfo& info = world_->getSolverInfo();
  // The multibody world already adds the second friction direction; say so explicitly because
  // grasps rely on it (a single direction lets a held box slide along the pads).
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  info.m_restitution = 0.0;
  // Joint feedback (the wrist F/T sensor) in each link's own frame with moments about the link's
  // centre of mass: SimArm's conversion to the sensor frame is then a constant transform. Both
  // flags are world-wide; SimArm relies on them staying false.
  info.m_jointFeedbackInWorldSpace = false;
  info.m_jointFeedbackInJointFrame = false;
}

BulletWorld::~BulletWorld() {
  for (auto& owned : bodies_) {
    world_->removeRigidBody(owned.body.get());
  }
  bodies_.clear();
}

void BulletWorld::setSettings(const PhysicsSettings& settings) {
  settings_ = settings;
  world_->setGravity(btVector3(0.0, 0.0, -settings_.gravity));
  world_->getSolverInfo().m_numIterations = settings_.solver_iterations;
}

void BulletWorld::step() {
  // maxSubSteps = 0: exactly one step of dt, no interpolation, no accumulator.
  world_->stepSimulation(settings_.dt_s, 0, settings_.dt_s);
  time_s_ += settings_.dt_s;
}

btRigidBody* BulletWorld::addBody(std::unique_ptr<btCollisionShape> shape,
                                  const Eigen::Isometry3d& T_world_body, double mass_kg,
                                  const SurfaceParams& surface) {
  btVector3 inertia(0.0, 0.0, 0.0);
  if (mass_kg > 0.0) {
    shape->calculateLocalInertia(mass_kg, inertia);
  }
  OwnedBody owned;
  owned.motion_state = std::make_unique<btDefaultMotionState>(toBtTransform(T_world_body));
  btRigidBody::btRigidBodyConstructionInfo info(mass_kg, owned.motion_state.get(), shape.get(),
                                                inertia);
  info.m_friction = surface.friction;
  info.m_rollingFriction = surface.rolling_friction;
  info.m_spinningFriction = surface.spinning_friction;
  info.m_restitution = 0.0;
  owned.body = std::make_unique<btRigidBody>(info);
  owned.shape = std::move(shape);
  if (mass_kg > 0.0) {
    world_->addRigidBody(owned.body.get());
  } else {
    world_->addRigidBody(owned.body.get(), collision_group::kStatic,
                         collision_group::kAll ^ collision_group::kStatic);
  }
  bodies_.push_back(std::move(owned));
  return bodies_.back().body.get();
}

btRigidBody* BulletWorld::addStaticBox(const Eigen::Isometry3d& T_world_body,
                                       const Eigen::Vector3d& half_extents_m,
                                       const SurfaceParams& surface) {
  auto shape = std::make_unique<btBoxShape>(toBt(half_extents_m));
  fitMargin(*shape, half_extents_m.minCoeff());
  return addBody(std::move(shape), T_world_body, 0.0, surface);
}

btRigidBody* BulletWorld::addDynamicBox(const Eigen::Isometry3d& T_world_body,
                                        const Eigen::Vector3d& half_extents_m, double mass_kg,
                                        const SurfaceParams& surface) {
  auto shape = std::make_unique<btBoxShape>(toBt(half_extents_m));
  fitMargin(*shape, half_extents_m.minCoeff());
  return addBody(std::move(shape), T_world_body, mass_kg, surface);
}

btRigidBody* BulletWorld::addStaticCylinder(const Eigen::Isometry3d& T_world_body, double radius_m,
                                            double half_height_m, const SurfaceParams& surface) {
  auto shape = std::make_unique<btCylinderShapeZ>(btVector3(radius_m, radius_m, half_height_m));
  fitMargin(*shape, std::min(radius_m, half_height_m));
  return addBody(std::move(shape), T_world_body, 0.0, surface);
}

btRigidBody* BulletWorld::addDynamicCylinder(const Eigen::Isometry3d& T_world_body, double radius_m,
                                             double half_height_m, double mass_kg,
                                             const SurfaceParams& surface) {
  auto shape = std::make_unique<btCylinderShapeZ>(btVector3(radius_m, radius_m, half_height_m));
  fitMargin(*shape, std::min(radius_m, half_height_m));
  return addBody(std::move(shape), T_world_body, mass_kg, surface);
}

bool BulletWorld::removeBody(btRigidBody* body) {
  auto it = std::find_if(bodies_.begin(), bodies_.end(),
                         [body](const OwnedBody& owned) { return owned.body.get() == body; });
  if (it == bodies_.end()) {
    return false;
  }
  world_->removeRigidBody(body);
  bodies_.erase(it);
  return true;
}

}  // namespace handover::sim
