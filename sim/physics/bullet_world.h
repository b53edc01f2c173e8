#pragma once
// The Bullet world every simulated part lives in: one fixed-step Featherstone dynamics world.
// Single-threaded and fixed-step so that the same inputs give bit-identical results.

#include <Eigen/Geometry>
#include <memory>
#include <vector>

class btBroadphaseInterface;
class btCollisionDispatcher;
class btCollisionShape;
class btDefaultCollisionConfiguration;
class btMultiBodyConstraintSolver;
class btMultiBodyDynamicsWorld;
class btRigidBody;
struct btDefaultMotionState;

namespace handover::sim {

struct PhysicsSettings {
  double dt_s = 1e-3;
  /// PGS iterations. At 20 a 20 N grasp of a 0.2 kg box slips 0.05 mm over a 0.3 m lift, joint
  /// rates track within 1e-3 rad/s and 40 N grips are reached; 10 is ~30 % cheaper but delivers
  /// only ~35 N of a 40 N grip and lets loaded poses sag (tests/physics).
  int solver_iterations = 20;
  double gravity = 9.81;  ///< m/s², along world -z.
};

/// Collision filter groups (bit masks) shared by every part, so parts can opt out of pairs
/// that never matter (e.g. the arm's links among themselves).
namespace collision_group {
constexpr int kDefault = 1;  // == btBroadphaseProxy::DefaultFilter
constexpr int kStatic = 2;   // == btBroadphaseProxy::StaticFilter
constexpr int kRobot = 64;   // the arm and gripper links
constexpr int kAll = -1;
}  // namespace collision_group

/// Surface properties of the simple bodies the world helpers create.
struct SurfaceParams {
  double friction = 0.6;  ///< Bullet multiplies the two bodies' coefficients.
  double rolling_friction = 0.0;
  double spinning_friction = 0.0;
};

class BulletWorld {
 public:
  explicit BulletWorld(const PhysicsSettings& settings = {});
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  /// One fixed step of settings().dt_s.
  void step();
  double time_s() const { return time_s_; }
  const PhysicsSettings& settings() const { return settings_; }
  /// Changes dt and iterations from the next step on; parts read dt every step, so motor
  /// impulse limits follow.
  void setSettings(const PhysicsSettings& settings);

  btMultiBodyDynamicsWorld& dynamics() { return *world_; }
  const btMultiBodyDynamicsWorld& dynamics() const { return *world_; }

  // Simple bodies, owned by the world (freed in its destructor or by removeBody). Restitution
  // is 0. Cylinders have their axis along the body's z.
  btRigidBody* addStaticBox(const Eigen::Isometry3d& T_world_body,
                            const Eigen::Vector3d& half_extents_m,
                            const SurfaceParams& surface = {});
  btRigidBody* addDynamicBox(const Eigen::Isometry3d& T_world_body,
                             const Eigen::Vector3d& half_extents_m, double mass_kg,
                             const SurfaceParams& surface = {});
  btRigidBody* addStaticCylinder(const Eigen::Isometry3d& T_world_body, double radius_m,
                                 double half_height_m, const SurfaceParams& surface = {});
  btRigidBody* addDynamicCylinder(const Eigen::Isometry3d& T_world_body, double radius_m,
                                  double half_height_m, double mass_kg,
                                  const SurfaceParams& surface = {});
  /// Removes and frees a body made by the helpers above; false if it is not one of them.
  bool removeBody(btRigidBody* body);

 private:
  btRigidBody* addBody(std::unique_ptr<btCollisionShape> shape,
                       const Eigen::Isometry3d& T_world_body, double mass_kg,
                       const SurfaceParams& surface);

  struct OwnedBody {
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btDefaultMotionState> motion_state;
    std::unique_ptr<btRigidBody> body;
  };

  PhysicsSettings settings_;
  double time_s_ = 0.0;
  // Declaration order is construction order; members are destroyed in reverse, so the world
  // goes before the solver, broadphase, dispatcher and configuration it points to.
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<btMultiBodyDynamicsWorld> world_;
  std::vector<OwnedBody> bodies_;
};

}  // namespace handover::sim
