#pragma once
// A Bullet rigid body that owns its shape and removes itself from the world when destroyed,
// so the world never holds a dangling body (no raw owning pointers, no init-order flags).

#include <BulletDynamics/Dynamics/btDynamicsWorld.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <Eigen/Geometry>
#include <memory>

#include "sim/render/draw_item.h"

namespace handover::sim {

struct BodySpec {
  MeshShape shape = MeshShape::Box;
  Eigen::Vector3d scale{0.05, 0.05,
                        0.05};  ///< As DrawItem::scale: half-extents / radii / half-height.
  double mass_kg = 0.0;         ///< 0 for static or kinematic bodies.
  bool kinematic = false;       ///< Moved by pose, not by forces (still pushes others).
  double friction = 0.8;
  double rolling_friction = 0.0;
  /// Soft contact for bodies a robot may press into (the human): stiffness per contact point.
  double contact_stiffness = 0.0;  ///< N/m; 0 keeps Bullet's rigid contact.
  double contact_damping = 0.0;    ///< N·s/m
  int collision_group = 1;
  int collision_mask = -1;
};

class RigidBody {
 public:
  RigidBody(btDynamicsWorld& world, const BodySpec& spec, const Eigen::Isometry3d& T_world_body);
  ~RigidBody();
  RigidBody(const RigidBody&) = delete;
  RigidBody& operator=(const RigidBody&) = delete;

  btRigidBody& bt() { return *body_; }
  const btRigidBody& bt() const { return *body_; }
  const BodySpec& spec() const { return spec_; }

  Eigen::Isometry3d T_world_body() const;
  Eigen::Vector3d linearVelocity() const;
  /// For kinematic bodies: the pose they move to during the next step.
  void setKinematicPose(const Eigen::Isometry3d& T_world_body);
  /// Teleport a dynamic body (resets its velocity).
  void resetPose(const Eigen::Isometry3d& T_world_body);

  DrawItem drawItem(const Material& material) const;

 private:
  btDynamicsWorld& world_;
  BodySpec spec_;
  std::unique_ptr<btCollisionShape> shape_;
  std::unique_ptr<btRigidBody> body_;
};

}  // namespace handover::sim
