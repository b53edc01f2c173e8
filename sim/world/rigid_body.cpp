#include "sim/world/rigid_body.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include "sim/physics/bt_convert.h"

namespace handover::sim {
namespace {

std::unique_ptr<btCollisionShape> makeShape(const BodySpec& spec) {
  switch (spec.shape) {
    case MeshShape::Box:
      return std::make_unique<btBoxShape>(toBt(spec.scale));
    case MeshShape::Cylinder:
      return std::make_unique<btCylinderShapeZ>(toBt(spec.scale));
    case MeshShape::Sphere:
      return std::make_unique<btSphereShape>(spec.scale.x());
  }
  return nullptr;
}

}  // namespace

RigidBody::RigidBody(btDynamicsWorld& world, const BodySpec& spec,
                     const Eigen::Isometry3d& T_world_body)
    : world_(world), spec_(spec), shape_(makeShape(spec)) {
  btVector3 inertia(0, 0, 0);
  const bool dynamic = spec.mass_kg > 0.0 && !spec.kinematic;
  if (dynamic)
    shape_->calculateLocalInertia(spec.mass_kg, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(dynamic ? spec.mass_kg : 0.0, nullptr, shape_.get(),
                                                inertia);
  info.m_startWorldTransform = toBtTransform(T_world_body);
  info.m_friction = spec.friction;
  info.m_rollingFriction = spec.rolling_friction;
  info.m_restitution = 0.0;
  body_ = std::make_unique<btRigidBody>(info);
  if (spec.kinematic) {
    body_->setCollisionFlags(body_->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    body_->setActivationState(DISABLE_DEACTIVATION);
  }
  if (spec.contact_stiffness > 0.0) {
    body_->setContactStiffnessAndDamping(spec.contact_stiffness, spec.contact_damping);
  }
  world_.addRigidBody(body_.get(), spec.collision_group, spec.collision_mask);
}

RigidBody::~RigidBody() {
  world_.removeRigidBody(body_.get());
}

Eigen::Isometry3d RigidBody::T_world_body() const {
  return toEigen(body_->getWorldTransform());
}

Eigen::Vector3d RigidBody::linearVelocity() const {
  return toEigen(body_->getLinearVelocity());
}

void RigidBody::setKinematicPose(const Eigen::Isometry3d& T_world_body) {
  // Only the world transform: Bullet's saveKinematicState derives the body's velocity from the
  // interpolation (previous) transform to this one, so contacts see the body move.
  body_->setWorldTransform(toBtTransform(T_world_body));
}

void RigidBody::resetPose(const Eigen::Isometry3d& T_world_body) {
  body_->setWorldTransform(toBtTransform(T_world_body));
  body_->setInterpolationWorldTransform(toBtTransform(T_world_body));
  body_->setLinearVelocity(btVector3(0, 0, 0));
  body_->setAngularVelocity(btVector3(0, 0, 0));
  body_->activate(true);
}

DrawItem RigidBody::drawItem(const Material& material) const {
  DrawItem item;
  item.shape = spec_.shape;
  item.T_world_body = T_world_body();
  item.scale = spec_.scale;
  item.material = material;
  return item;
}

}  // namespace handover::sim
