#include "sim/world/human_body.h"

#include <algorithm>
#include <cmath>

#include "sim/physics/bt_convert.h"
#include "sim/physics/bullet_world.h"
#include "sim/scenario/human_geometry.h"
#include "sim/world/sim_object.h"

namespace handover::sim {
namespace {

// Human parts never collide with each other (the forearm overlaps the palm at the wrist), and
// the kinematic ones not with the furniture either (the legs stand on the floor: a contact
// Bullet would otherwise test every step for nothing). The palm still meets the table.
constexpr int kHumanGroup = 128;
constexpr int kPalmMask = collision_group::kAll & ~kHumanGroup;
constexpr int kHumanMask = kPalmMask & ~collision_group::kStatic;

constexpr double kPalmHalfLength = 0.045;  // along the fingers (palm x)
constexpr double kPalmHalfWidth = 0.042;   // across the knuckles (palm y)
constexpr double kPalmHalfThickness = 0.014;
/// A giver's hand holding an object by its lower part leaves at least this much of its top
/// free (HumanBody::startHolding), and holds at least kMinHeldBand of it.
constexpr double kFreeTopBand = 0.03;
constexpr double kMinHeldBand = 0.01;
constexpr double kUpperArmRadius = 0.045;
constexpr double kForearmRadius = 0.036;
constexpr double kHipHeight = 0.87;
constexpr double kTorsoHalfHeight = 0.29;
constexpr double kHeadRadius = 0.105;
constexpr double kHeadHeight = 1.63;
constexpr double kNeckHeight = 1.50;

Eigen::Isometry3d translation(const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = p;
  return T;
}

/// Pose of a z-axis cylinder spanning a → b.
Eigen::Isometry3d segmentPose(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), b - a).toRotationMatrix();
  T.translation() = 0.5 * (a + b);
  return T;
}

/// Two-link arm: the elbow for a shoulder and a wrist, bending toward the direction `pole`.
Eigen::Vector3d elbowFor(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& wrist,
                         const Eigen::Vector3d& pole) {
  const double a = human::kUpperArm_m;
  const double b = human::kForearm_m;
  const Eigen::Vector3d to_wrist = wrist - shoulder;
  const double d = std::clamp(to_wrist.norm(), std::abs(a - b) + 1e-3, a + b - 1e-4);
  const Eigen::Vector3d u = to_wrist.normalized();
  const double cos_alpha = std::clamp((a * a + d * d - b * b) / (2.0 * a * d), -1.0, 1.0);
  Eigen::Vector3d n = pole - pole.dot(u) * u;
  if (n.norm() < 1e-6)
    n = u.unitOrthogonal();
  n.normalize();
  return shoulder + a * cos_alpha * u + a * std::sqrt(1.0 - cos_alpha * cos_alpha) * n;
}

Eigen::Vector3d clampNorm(const Eigen::Vector3d& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm ? Eigen::Vector3d(v * (max_norm / n)) : v;
}

BodySpec partSpec(MeshShape shape, const Eigen::Vector3d& scale, const HumanBodyParams& p) {
  BodySpec s;
  s.shape = shape;
  s.scale = scale;
  s.kinematic = true;
  s.friction = 0.9;
  s.contact_stiffness = p.skin_stiffness_n_per_m;
  s.contact_damping = p.skin_damping_n_s_per_m;
  s.collision_group = kHumanGroup;
  s.collision_mask = kHumanMask;
  return s;
}

Eigen::Isometry3d poseOf(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.toRotationMatrix();
  T.translation() = p;
  return T;
}

}  // namespace

HumanBody::HumanBody(btDynamicsWorld& world, ContactRecorder& contacts, const HumanParams& params,
                     const HumanBodyParams& body)
    : world_(world),
      contacts_(contacts),
      params_(params),
      body_(body),
      arm_(params.active_arm),
      stature_(params.shoulder_height_m / human::kShoulderHeight_m) {
  const Eigen::Isometry3d& T = params_.T_world_human;
  auto part = [&](MeshShape shape, const Eigen::Vector3d& scale, const Eigen::Vector3d& p_human) {
    return std::make_unique<RigidBody>(world_, partSpec(shape, scale, body_),
                                       T * translation(p_human));
  };
  const double hip = kHipHeight * stature_;
  const double torso_half = kTorsoHalfHeight * stature_;
  legs_ = part(MeshShape::Box, {0.10, 0.17, hip / 2}, {0, 0, hip / 2});
  torso_ = part(MeshShape::Box, {human::kTorsoHalfDepth_m, human::kTorsoHalfWidth_m, torso_half},
                {0, 0, hip + torso_half});
  neck_ = part(MeshShape::Cylinder, {0.05, 0.05, 0.05}, {0, 0, kNeckHeight * stature_});
  head_ = part(MeshShape::Sphere, {kHeadRadius, kHeadRadius, kHeadRadius},
               {0, 0, kHeadHeight * stature_});
  const Eigen::Vector3d upper_scale{kUpperArmRadius, kUpperArmRadius, human::kUpperArm_m / 2};
  const Eigen::Vector3d fore_scale{kForearmRadius, kForearmRadius, human::kForearm_m / 2};
  upper_arm_ = part(MeshShape::Cylinder, upper_scale, {0, 0, 1.2});
  forearm_ = part(MeshShape::Cylinder, fore_scale, {0.2, 0, 1.0});
  rest_upper_arm_ = part(MeshShape::Cylinder, upper_scale, {0, 0.25, 1.2});
  rest_forearm_ = part(MeshShape::Cylinder, fore_scale, {0.05, 0.25, 0.9});
  rest_hand_ = part(MeshShape::Box, {kPalmHalfLength, kPalmHalfThickness, kPalmHalfWidth},
                    {0.1, 0.25, 0.75});

  BodySpec palm =
      partSpec(MeshShape::Box, {kPalmHalfLength, kPalmHalfWidth, kPalmHalfThickness}, body_);
  palm.kinematic = false;
  palm.mass_kg = body_.palm_mass_kg;
  palm.collision_mask = kPalmMask;
  palm_ = std::make_unique<RigidBody>(world_, palm, T * translation({0.45, -0.15, 1.05}));
  // The arm carries the hand's weight: the spring-damper of driveHand() is all that holds it.
  palm_->bt().setFlags(palm_->bt().getFlags() | BT_DISABLE_WORLD_GRAVITY);
  palm_->bt().setGravity(btVector3(0, 0, 0));
  palm_->bt().setActivationState(DISABLE_DEACTIVATION);
  palm_->bt().setDamping(0.0, 0.0);
  T_world_palm_target_ = palm_->T_world_body();

  const std::pair<RigidBody*, const char*> names[] = {
      {legs_.get(), "human_legs"},
      {torso_.get(), "human_torso"},
      {neck_.get(), "human_neck"},
      {head_.get(), "human_head"},
      {upper_arm_.get(), "human_upper_arm"},
      {forearm_.get(), "human_forearm"},
      {rest_upper_arm_.get(), "human_other_upper_arm"},
      {rest_forearm_.get(), "human_other_forearm"},
      {rest_hand_.get(), "human_other_hand"},
      {palm_.get(), "human_palm"}};
  for (const auto& [body_part, name] : names) {
    contacts_.tag(&body_part->bt(), BodyTag{name, BodyOwner::Human, -1});
  }
}

HumanBody::~HumanBody() {
  release();
  for (RigidBody* part :
       {legs_.get(), torso_.get(), neck_.get(), head_.get(), upper_arm_.get(), forearm_.get(),
        rest_upper_arm_.get(), rest_forearm_.get(), rest_hand_.get(), palm_.get()}) {
    contacts_.untag(&part->bt());
  }
}

void HumanBody::placeHand(const HumanIntent& intent) {
  T_world_palm_target_ =
      params_.T_world_human * poseOf(intent.palm_target_human, intent.R_human_palm);
  palm_->resetPose(T_world_palm_target_);
  closure_ = intent.closure;
  pointing_ = intent.pointing;
  point_object_id_ = intent.point_object_id;
  poseKinematicParts(intent);
}

void HumanBody::startHolding(SimObject& object, const HumanIntent& intent) {
  const Eigen::Isometry3d& T_world_human = params_.T_world_human;
  placeHand(intent);

  // The object stands upright against the palm (along the palm normal). A normal giver holds its
  // lower part, leaving the top free for the robot's fingers; with fingers across the grasp
  // area the hand holds it in the middle, fingers over the part the robot would grasp.
  const Eigen::Vector3d normal_human = intent.R_human_palm * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d half = object.spec().halfExtents();
  const double half_along_normal = normal_human.cwiseAbs().dot(half);
  Eigen::Vector3d centre_human =
      intent.palm_target_human + normal_human * (half_along_normal + kPalmHalfThickness + 0.001);
  if (std::abs(normal_human.z()) < 0.5 && !intent.fingers_across_grasp_area) {
    // The palm's top edge 6 cm above the object's bottom: the hand holds the bottom part only,
    // and leaves at least the top kFreeTopBand free, as on the shortest catalogue objects it
    // was set on (the 9 cm cups and pill bottle). Without that bound the 8.4 cm palm covered
    // the whole side of the 5 cm red cube and reached 1 cm over its top: no free part for a
    // receiver's fingers (000 Fig. 3; 003 §IV-A segments the held object as what reaches
    // beyond the hand), nobody hands a cube over hidden behind the palm, and the robot's pads,
    // closing across the palm, squeezed it (population 2026: all 5 red-cube givers ended
    // `timeout` after 2–5 failed closes, pop-2026-411 with 38.2 N on the palm).
    const double palm_top_above_bottom =
        std::max(kMinHeldBand, std::min(0.06, 2.0 * half.z() - kFreeTopBand));
    centre_human.z() += std::max(0.0, half.z() - (palm_top_above_bottom - kPalmHalfWidth));
  }
  object.body().resetPose(T_world_human * translation(centre_human));
  closure_ = 1.0;
  fingers_across_ = intent.fingers_across_grasp_area;
  attach(object);
}

namespace {

/// The deepest overlap of one body with another (Bullet's pair test, which also runs between
/// bodies whose collisions are switched off) and the direction that takes the other out of it.
struct OverlapCallback : btCollisionWorld::ContactResultCallback {
  explicit OverlapCallback(const btCollisionObject* body) : body_(body) {}
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    const double depth = -cp.getDistance();
    if (depth > depth_m) {
      depth_m = depth;
      // The normal on the second body points from it toward the first.
      const Eigen::Vector3d n = toEigen(cp.m_normalWorldOnB);
      out_of_body = w0->getCollisionObject() == body_ ? Eigen::Vector3d(-n) : n;
    }
    return 0;
  }
  const btCollisionObject* body_;
  double depth_m = 0.0;
  Eigen::Vector3d out_of_body = Eigen::Vector3d::Zero();
};

}  // namespace

void HumanBody::attach(SimObject& object) {
  held_ = &object;
  // A hand closing on an object it touches holds it where it touches it, not inside the palm.
  // A re-grip (after the grip gave way: the object knocked against the torso as the hand goes
  // behind the back) finds them overlapping by the millimetres the object was pushed into the
  // soft palm; held at that overlap, with collisions off between them, the next break re-grips
  // deeper (1.7, 3.8, 5.8 … 19 mm), and the moment the hand lets go the skin springs back in one
  // step: 40–50 N on the palm, charged to the robot if it grips the object then (population
  // 2026: pop-2026-166, 252, 258, all `hidden`). So the grip is fixed with the object out of it.
  Eigen::Isometry3d T_world_object_held = object.T_world_object();
  OverlapCallback overlap(&palm_->bt());
  world_.contactPairTest(&palm_->bt(), &object.body().bt(), overlap);
  if (overlap.depth_m > 0.0)
    T_world_object_held.translation() += overlap.out_of_body * overlap.depth_m;
  const Eigen::Isometry3d T_object_palm = T_world_object_held.inverse() * palm_->T_world_body();
  grip_ = std::make_unique<btFixedConstraint>(
      palm_->bt(), object.body().bt(), btTransform::getIdentity(), toBtTransform(T_object_palm));
  // Bullet compares per-row impulses with this; rows are solved once per fixed step.
  grip_->setBreakingImpulseThreshold(body_.grip_strength_n * dt_s_);
  world_.addConstraint(grip_.get(), /*disableCollisionsBetweenLinkedBodies=*/true);
  // The holding arm and what its hand holds move as one: a box or a book held upright against
  // the palm reaches past the wrist, over the forearm (population 2026: the cereal, shoe and
  // cracker boxes and the book overlapped the kinematic forearm by 1-14 mm and were shot away
  // as the hand moved out, the grip broken — the giver then held nothing and the robot found
  // nothing to take). Collisions between them come back once they are apart after the release.
  armIgnores(object, true);
  object.body().bt().activate(true);
}

void HumanBody::armIgnores(SimObject& object, bool ignore) {
  if (ignore && arm_ignores_ != nullptr && arm_ignores_ != &object)
    armIgnores(*arm_ignores_, false);
  for (RigidBody* part : {upper_arm_.get(), forearm_.get()})
    object.body().bt().setIgnoreCollisionCheck(&part->bt(), ignore);
  arm_ignores_ = ignore ? &object : nullptr;
}

void HumanBody::restoreArmCollisionsOnceApart() {
  if (arm_ignores_ == nullptr || arm_ignores_ == held_)
    return;
  for (RigidBody* part : {upper_arm_.get(), forearm_.get()}) {
    OverlapCallback overlap(&part->bt());
    world_.contactPairTest(&part->bt(), &arm_ignores_->body().bt(), overlap);
    if (overlap.depth_m > 0.0)
      return;
  }
  armIgnores(*arm_ignores_, false);
}

void HumanBody::release() {
  if (grip_) {
    world_.removeConstraint(grip_.get());
    grip_.reset();
  }
  if (held_ != nullptr)
    held_->body().bt().activate(true);
  held_ = nullptr;
}

void HumanBody::applyIntent(const HumanIntent& intent, double dt_s,
                            std::span<SimObject* const> objects) {
  dt_s_ = dt_s;
  fingers_across_ = intent.fingers_across_grasp_area;
  pointing_ = intent.pointing;
  point_object_id_ = intent.point_object_id;

  // Fingers move at a human pace.
  const double max_step = dt_s / human::kFingerMotionTime_s;
  closure_ += std::clamp(intent.closure - closure_, -max_step, max_step);

  if (held_ != nullptr && (!intent.grip || !grip_->isEnabled()))
    release();
  if (held_ == nullptr && intent.grip && closure_ >= 0.6) {
    for (SimObject* object : objects) {
      if (contacts_.touching(&palm_->bt(), object->collider())) {
        attach(*object);
        break;
      }
    }
  }

  const Eigen::Isometry3d previous_target = T_world_palm_target_;
  T_world_palm_target_ =
      params_.T_world_human * poseOf(intent.palm_target_human, intent.R_human_palm);
  target_velocity_world_ =
      (T_world_palm_target_.translation() - previous_target.translation()) / dt_s;
  pull_force_world_ = params_.T_world_human.linear() * intent.pull_force_human;

  driveHand();
  poseKinematicParts(intent);
  restoreArmCollisionsOnceApart();
}

void HumanBody::driveHand() {
  btRigidBody& palm = palm_->bt();
  const Eigen::Isometry3d T = palm_->T_world_body();
  const Eigen::Vector3d v = toEigen(palm.getLinearVelocity());
  const Eigen::Vector3d w = toEigen(palm.getAngularVelocity());
  // The arm's endpoint spring-damper (damping relative to the moving target, so a wandering
  // hand does not lag) plus the intended push or pull, limited to what an arm can do.
  const Eigen::Vector3d error = T_world_palm_target_.translation() - T.translation();
  const Eigen::Vector3d force =
      clampNorm(body_.hand_stiffness_n_per_m * error +
                    body_.hand_damping_n_s_per_m * (target_velocity_world_ - v) + pull_force_world_,
                body_.hand_max_force_n);
  const Eigen::AngleAxisd rot_error(T_world_palm_target_.linear() * T.linear().transpose());
  const Eigen::Vector3d torque =
      clampNorm(body_.hand_rot_stiffness_nm_per_rad * rot_error.angle() * rot_error.axis() -
                    body_.hand_rot_damping_nm_s_per_rad * w,
                body_.hand_max_torque_nm);
  applied_force_world_ = force;
  palm.applyCentralForce(toBt(force));
  palm.applyTorque(toBt(torque));
}

void HumanBody::poseKinematicParts(const HumanIntent& intent) {
  const Eigen::Isometry3d& T = params_.T_world_human;
  const Eigen::Vector3d lean(intent.torso_lean_m, 0, 0);
  torso_->setKinematicPose(
      T * translation(Eigen::Vector3d(0, 0, (kHipHeight + kTorsoHalfHeight) * stature_) + lean));
  neck_->setKinematicPose(T * translation(Eigen::Vector3d(0, 0, kNeckHeight * stature_) + lean));
  Eigen::Isometry3d T_human_head =
      translation(Eigen::Vector3d(0, 0, kHeadHeight * stature_) + lean);
  T_human_head.linear() =
      Eigen::AngleAxisd(intent.head_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  head_->setKinematicPose(T * T_human_head);

  // The active arm follows the real palm, so arm and hand always meet at the wrist; the elbow
  // hangs down and out as a relaxed arm's does.
  const double side = arm_ == Arm::Right ? -1.0 : 1.0;
  const Eigen::Vector3d wrist =
      palm_->T_world_body() * Eigen::Vector3d(-human::kWristToPalm_m, 0, 0);
  const Eigen::Vector3d shoulder =
      T * human::shoulder(arm_, params_.shoulder_height_m, intent.torso_lean_m);
  const Eigen::Vector3d pole = T.linear() * Eigen::Vector3d(-0.2, side * 0.6, -1.0);
  const Eigen::Vector3d elbow = elbowFor(shoulder, wrist, pole);
  upper_arm_->setKinematicPose(segmentPose(shoulder, elbow));
  forearm_->setKinematicPose(segmentPose(elbow, wrist));

  // The other arm hangs at the side, forearm a little forward.
  const Arm other = arm_ == Arm::Right ? Arm::Left : Arm::Right;
  const Eigen::Vector3d rest_shoulder =
      human::shoulder(other, params_.shoulder_height_m, intent.torso_lean_m);
  const Eigen::Vector3d rest_elbow = rest_shoulder + Eigen::Vector3d(0, 0, -human::kUpperArm_m);
  const Eigen::Vector3d rest_wrist = rest_elbow + Eigen::Vector3d(0.10, 0, -0.25);
  rest_upper_arm_->setKinematicPose(segmentPose(T * rest_shoulder, T * rest_elbow));
  rest_forearm_->setKinematicPose(segmentPose(T * rest_elbow, T * rest_wrist));
  rest_hand_->setKinematicPose(T * translation(rest_wrist + Eigen::Vector3d(0.03, 0, -0.06)));
}

HumanSenses HumanBody::senses(std::span<SimObject* const> objects,
                              std::span<const btCollisionObject* const> robot_fingers) const {
  HumanSenses s;
  for (const SimObject* object : objects) {
    if (contacts_.touching(&palm_->bt(), object->collider()))
      s.object_touches_palm = true;
  }
  s.holds_object = held_ != nullptr;
  if (held_ != nullptr && robot_fingers.size() == 2) {
    const double left = contacts_.forceBetween(robot_fingers[0], held_->collider());
    const double right = contacts_.forceBetween(robot_fingers[1], held_->collider());
    s.robot_grips_held_object = left > 0.0 && right > 0.0;
    s.robot_grip_force_n = s.robot_grips_held_object ? std::min(left, right) : 0.0;
  }
  const Eigen::Isometry3d T_human_world = params_.T_world_human.inverse();
  s.palm_position_human = T_human_world * palm_->T_world_body().translation();
  // Quasi-static: what the world pushes on the hand is what the arm pushes back with.
  s.external_force_on_hand_human = -(T_human_world.linear() * applied_force_world_);
  if (pointing_) {
    // The pointer looks at the object it wants: it knows where that is.
    for (const SimObject* object : objects) {
      if (object->spec().id == point_object_id_) {
        s.pointed_object_human = T_human_world * object->T_world_object().translation();
        break;
      }
    }
  }
  return s;
}

HumanBody::Joints HumanBody::joints() const {
  // Read back from the posed segments (segmentPose: centre between the ends, z along them), so
  // the joints are where the drawn body is, whatever pose the intent asked for.
  auto arm = [](const RigidBody& upper, const RigidBody& fore, const Eigen::Vector3d& hand) {
    const Eigen::Isometry3d U = upper.T_world_body();
    const Eigen::Isometry3d F = fore.T_world_body();
    ArmJoints j;
    j.shoulder = U.translation() - U.linear().col(2) * (human::kUpperArm_m / 2);
    j.elbow = U.translation() + U.linear().col(2) * (human::kUpperArm_m / 2);
    j.wrist = 2.0 * F.translation() - j.elbow;
    j.hand = hand;
    return j;
  };
  Joints j;
  j.head = head_->T_world_body().translation();
  j.neck = neck_->T_world_body().translation();
  j.torso = torso_->T_world_body().translation();
  const Eigen::Isometry3d& T = params_.T_world_human;
  j.hip_left = T * Eigen::Vector3d(0, 0.09, kHipHeight * stature_);
  j.hip_right = T * Eigen::Vector3d(0, -0.09, kHipHeight * stature_);
  const ArmJoints active = arm(*upper_arm_, *forearm_, palm_->T_world_body().translation());
  const ArmJoints rest =
      arm(*rest_upper_arm_, *rest_forearm_, rest_hand_->T_world_body().translation());
  j.left = arm_ == Arm::Left ? active : rest;
  j.right = arm_ == Arm::Right ? active : rest;
  return j;
}

Eigen::Isometry3d HumanBody::T_world_head() const {
  return head_->T_world_body();
}

Eigen::Isometry3d HumanBody::T_world_face() const {
  // The face plate sits on the front of the head, facing where the head looks (human +x).
  return head_->T_world_body() * translation({kHeadRadius - 0.012, 0, -0.005});
}

}  // namespace handover::sim
