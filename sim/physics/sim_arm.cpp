#include "sim/physics/sim_arm.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointFeedback.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>

#include "sim/physics/bt_convert.h"
#include "sim/physics/bullet_world.h"
#include "sim/physics/finger_gear.h"

namespace handover::sim {

namespace {

constexpr double kArmFriction = 0.5;
constexpr double kHoldGain_1_s = 20.0;         // protective stop: joint position correction
constexpr double kResolvedRateDamping = 0.01;  // DLS damping near singularities
constexpr double kGearMaxForceN = 1000.0;      // finger coupling: rigid for any grip force

std::unique_ptr<btCollisionShape> makeShape(const ShapePart& part) {
  std::unique_ptr<btConvexInternalShape> shape;
  double smallest = part.scale.minCoeff();
  switch (part.shape) {
    case MeshShape::Box:
      shape = std::make_unique<btBoxShape>(toBt(part.scale));
      break;
    case MeshShape::Cylinder:
      shape = std::make_unique<btCylinderShapeZ>(toBt(part.scale));
      break;
    case MeshShape::Sphere:
      shape = std::make_unique<btSphereShape>(part.scale.x());
      smallest = part.scale.x();
      break;
  }
  // Bullet keeps the margin inside boxes and cylinders; keep it small for thin parts (pads).
  shape->setMargin(std::min(0.004, 0.2 * smallest));
  return shape;
}

}  // namespace

SimArm::SimArm(BulletWorld& world, const ArmParams& params, const Eigen::Isometry3d& T_world_base,
               std::uint64_t noise_seed)
    : world_(world),
      params_(params),
      kinematics_(params),
      geometry_(makeArmGeometry(params)),
      T_world_base_(T_world_base),
      ft_model_(params.ft, noise_seed) {
  build();
  resetGripperWidth(params_.gripper.max_opening_m);
  resetJointPositions(params_.home_q);
}

SimArm::~SimArm() {
  btMultiBodyDynamicsWorld& w = world_.dynamics();
  for (auto& c : constraints_) {
    w.removeMultiBodyConstraint(c.get());
  }
  for (auto& col : colliders_) {
    if (col) {
      w.removeCollisionObject(col.get());
    }
  }
  w.removeCollisionObject(pedestal_.get());
  w.removeMultiBody(body_.get());
}

void SimArm::build() {
  btMultiBodyDynamicsWorld& w = world_.dynamics();
  const int robot = collision_group::kRobot;
  const int all = collision_group::kAll;

  // Collision shape of a body: its colliding parts in its COM frame.
  auto bodyShape = [this](const BodyGeometry& g) -> btCollisionShape* {
    std::vector<const ShapePart*> parts;
    for (const ShapePart& part : g.parts) {
      if (part.collides) {
        parts.push_back(&part);
      }
    }
    const Eigen::Isometry3d T_com_joint(Eigen::Translation3d(-g.com_joint));
    const bool single =
        parts.size() == 1 &&
        (T_com_joint * parts[0]->T_joint_part).isApprox(Eigen::Isometry3d::Identity());
    if (single) {
      shapes_.push_back(makeShape(*parts[0]));
      return shapes_.back().get();
    }
    auto compound = std::make_unique<btCompoundShape>(false, static_cast<int>(parts.size()));
    for (const ShapePart* part : parts) {
      shapes_.push_back(makeShape(*part));
      compound->addChildShape(toBtTransform(T_com_joint * part->T_joint_part),
                              shapes_.back().get());
    }
    shapes_.push_back(std::move(compound));
    return shapes_.back().get();
  };

  // Finger pad collision: two spheres on the pad's centre line, touching the pad's inner and
  // outer face planes, at 60 % of the half grip height above and below the pad centre. Against
  // a flat face that is one contact point per sphere where a box pad gives four: half the
  // contact rows (test_arm, gripping a box face-on: ~64 -> ~49 us per step). The two points, spaced
  // along the tool axis, still resist the held object's turning about the closing axis, and the
  // pair of pads resists the other rotations through friction. Measured: spheres nearer the pad
  // ends shift the (statically indeterminate) squeeze towards one pad, up to 12 N of a 10 N grip;
  // nearer the centre the held box tilts and slips more (0.2 mm at 50 %, 0.07 mm here).
  // Trade-off: the pad's corners and its last ~4 mm at each end do not collide.
  auto padShape = [this](const BodyGeometry& g) -> btCollisionShape* {
    const Eigen::Vector3d half = g.parts.front().scale;  // the pad box, centred on the joint
    auto compound = std::make_unique<btCompoundShape>(false, 2);
    for (double side : {-1.0, 1.0}) {
      shapes_.push_back(std::make_unique<btSphereShape>(half.y()));
      const Eigen::Vector3d centre(0.0, 0.0, side * 0.6 * half.z());
      compound->addChildShape(
          toBtTransform(Eigen::Isometry3d(Eigen::Translation3d(centre - g.com_joint))),
          shapes_.back().get());
    }
    shapes_.push_back(std::move(compound));
    return shapes_.back().get();
  };

  // Fixed base; its collision is the static pedestal below, so no base collider.
  body_ = std::make_unique<btMultiBody>(kNumLinks, 1.0, btVector3(0.1, 0.1, 0.1),
                                        /*fixedBase=*/true, /*canSleep=*/false);
  body_->setBaseWorldTransform(toBtTransform(T_world_base_));
  const btQuaternion identity = btQuaternion::getIdentity();

  Eigen::Vector3d parent_com = Eigen::Vector3d::Zero();  // the base frame origin
  for (int i = 0; i < kNumArmJoints; ++i) {
    const BodyGeometry& g = geometry_.links[static_cast<std::size_t>(i)];
    body_->setupRevolute(i, g.mass_kg, toBt(g.inertia_diag), i - 1, identity,
                         toBt(kinematics_.axis(i)), toBt(kinematics_.pivot(i) - parent_com),
                         toBt(g.com_joint), true);
    parent_com = g.com_joint;
  }
  const BodyGeometry& tool = geometry_.links[kToolLink];
  body_->setupFixed(kToolLink, tool.mass_kg, toBt(tool.inertia_diag), kToolLink - 1, identity,
                    toBt(-parent_com), toBt(tool.com_joint), true);
  const BodyGeometry& left = geometry_.links[kFingerLeftLink];
  const BodyGeometry& right = geometry_.links[kFingerRightLink];
  body_->setupPrismatic(kFingerLeftLink, left.mass_kg, toBt(left.inertia_diag), kToolLink, identity,
                        btVector3(0, 1, 0),
                        toBt(geometry_.finger_left_origin_flange - tool.com_joint),
                        btVector3(0, 0, 0), true);
  body_->setupPrismatic(kFingerRightLink, right.mass_kg, toBt(right.inertia_diag), kToolLink,
                        identity, btVector3(0, -1, 0),
                        toBt(geometry_.finger_right_origin_flange - tool.com_joint),
                        btVector3(0, 0, 0), true);
  body_->finalizeMultiDof();
  // A robot controller holds the arm: no artificial damping, never asleep.
  body_->setLinearDamping(0.0);
  body_->setAngularDamping(0.0);
  body_->setHasSelfCollision(false);

  tool_feedback_ = std::make_unique<btMultiBodyJointFeedback>();
  body_->getLink(kToolLink).m_jointFeedback = tool_feedback_.get();
  w.addMultiBody(body_.get());

  colliders_.resize(kNumLinks);
  for (int i = 0; i < kNumLinks; ++i) {
    const BodyGeometry& g = geometry_.links[static_cast<std::size_t>(i)];
    auto col = std::make_unique<btMultiBodyLinkCollider>(body_.get(), i);
    col->setCollisionShape(i >= kFingerLeftLink ? padShape(g) : bodyShape(g));
    col->setFriction(i >= kFingerLeftLink ? params_.gripper.pad_friction : kArmFriction);
    col->setRestitution(0.0);
    col->setActivationState(DISABLE_DEACTIVATION);
    // The arm's own links never collide with each other (the controller keeps it out of
    // self-collision, and the pairs would cost narrowphase time every step).
    w.addCollisionObject(col.get(), robot, all ^ robot);
    body_->getLink(i).m_collider = col.get();
    colliders_[static_cast<std::size_t>(i)] = std::move(col);
  }

  // Pedestal: static, part of the arm for contact ground truth, never paired with its links.
  {
    pedestal_ = std::make_unique<btCollisionObject>();
    btCompoundShape* shape = nullptr;
    auto compound = std::make_unique<btCompoundShape>(false, 1);
    for (const ShapePart& part : geometry_.pedestal) {
      shapes_.push_back(makeShape(part));
      compound->addChildShape(toBtTransform(part.T_joint_part), shapes_.back().get());
    }
    shape = compound.get();
    shapes_.push_back(std::move(compound));
    pedestal_->setCollisionShape(shape);
    pedestal_->setWorldTransform(toBtTransform(T_world_base_));
    pedestal_->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
    pedestal_->setFriction(kArmFriction);
    const int group = collision_group::kStatic | robot;
    w.addCollisionObject(pedestal_.get(), group, all ^ group);
  }

  const double dt = world_.settings().dt_s;
  for (int i = 0; i < kNumArmJoints; ++i) {
    const JointSpec& j = params_.joints[static_cast<std::size_t>(i)];
    auto motor = std::make_unique<btMultiBodyJointMotor>(body_.get(), i, 0.0, j.max_torque_nm * dt);
    joint_motors_[static_cast<std::size_t>(i)] = motor.get();
    constraints_.push_back(std::move(motor));
    constraints_.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(
        body_.get(), i, j.lower_rad, j.upper_rad));
  }
  const double half_travel = 0.5 * params_.gripper.max_opening_m;
  for (int link : {kFingerLeftLink, kFingerRightLink}) {
    constraints_.push_back(
        std::make_unique<btMultiBodyJointLimitConstraint>(body_.get(), link, 0.0, half_travel));
  }
  // A motor per finger, each limited to the clamping force; the gear makes the fingers mirror
  // each other (ratio -1 on mirrored axes: equal opening), so they close symmetrically about
  // the tool axis and a sideways push on the object goes into the gripper body instead of
  // sliding it along the closing axis.
  for (int f = 0; f < 2; ++f) {
    auto motor =
        std::make_unique<btMultiBodyJointMotor>(body_.get(), kFingerLeftLink + f, 0.0, 0.0);
    finger_motors_[static_cast<std::size_t>(f)] = motor.get();
    constraints_.push_back(std::move(motor));
  }
  auto gear =
      std::make_unique<FingerGear>(body_.get(), kFingerLeftLink, kFingerRightLink, kToolLink, -1.0);
  gear->setErp(1.0);  // also pull position drift between the fingers back to zero
  gear->setMaxAppliedImpulse(kGearMaxForceN * dt);
  finger_gear_ = gear.get();
  constraints_.push_back(std::move(gear));
  for (auto& c : constraints_) {
    c->finalizeMultiDof();
    w.addMultiBodyConstraint(c.get());
  }
}

void SimArm::syncTransforms() {
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  body_->forwardKinematics(world_to_local, local_origin);
  body_->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
}

void SimArm::resetJointPositions(const Vector6d& q) {
  const Vector6d q_clamped = kinematics_.clampToLimits(q);
  for (int i = 0; i < kNumArmJoints; ++i) {
    body_->setJointPos(i, q_clamped(i));
    body_->setJointVel(i, 0.0);
  }
  syncTransforms();
  q_hold_ = q_clamped;
  qd_reference_.setZero();
  mode_ = Mode::Hold;
}

void SimArm::resetGripperWidth(double width_m) {
  const double half = 0.5 * std::clamp(width_m, 0.0, params_.gripper.max_opening_m);
  for (int link : {kFingerLeftLink, kFingerRightLink}) {
    body_->setJointPos(link, half);
    body_->setJointVel(link, 0.0);
  }
  syncTransforms();
  gripper_target_width_m_ = 2.0 * half;
  gripper_max_force_n_ = params_.gripper.max_grip_force_n;
}

void SimArm::commandJointVelocities(const Vector6d& qd) {
  qd_command_ = qd;
  mode_ = Mode::JointVelocity;
}

void SimArm::commandTcpTwist(const Twist& v_world_tcp) {
  twist_command_ = v_world_tcp;
  mode_ = Mode::TcpTwist;
}

void SimArm::commandGripper(double target_width_m, double max_force_n) {
  gripper_target_width_m_ = std::clamp(target_width_m, 0.0, params_.gripper.max_opening_m);
  gripper_max_force_n_ = std::clamp(max_force_n, 0.0, params_.gripper.max_grip_force_n);
}

void SimArm::protectiveStop() {
  q_hold_ = q();
  mode_ = Mode::Hold;
}

Vector6d SimArm::limitVelocities(const Vector6d& qd_wanted) const {
  const double dt = world_.settings().dt_s;
  const Vector6d q_now = q();
  Vector6d qd = qd_wanted;
  for (int i = 0; i < kNumArmJoints; ++i) {
    const JointSpec& j = params_.joints[static_cast<std::size_t>(i)];
    // Never faster than the joint can go, and brake at the joint's deceleration so it stops at
    // the limit: stopping dead in one step would kick the neighbouring joints past their speed.
    qd(i) = std::clamp(qd(i), -j.max_speed_rad_s, j.max_speed_rad_s);
    const double to_upper = std::max(0.0, j.upper_rad - q_now(i));
    const double to_lower = std::max(0.0, q_now(i) - j.lower_rad);
    const double a = j.max_accel_rad_s2;
    qd(i) = std::clamp(qd(i), -std::min(std::sqrt(2.0 * a * to_lower), to_lower / dt),
                       std::min(std::sqrt(2.0 * a * to_upper), to_upper / dt));
  }
  return qd;
}

Vector6d SimArm::limitAcceleration(const Vector6d& qd_wanted) const {
  // One scale for the whole change keeps the joints' velocity changes proportional, so a tcp
  // twist changes direction along a straight line in joint-velocity space.
  const double dt = world_.settings().dt_s;
  const Vector6d change = qd_wanted - qd_reference_;
  double scale = 1.0;
  for (int i = 0; i < kNumArmJoints; ++i) {
    const double max_change = params_.joints[static_cast<std::size_t>(i)].max_accel_rad_s2 * dt;
    if (std::abs(change(i)) > max_change) {
      scale = std::min(scale, max_change / std::abs(change(i)));
    }
  }
  return qd_reference_ + scale * change;
}

void SimArm::preStep() {
  const double dt = world_.settings().dt_s;
  Vector6d qd_target = Vector6d::Zero();
  switch (mode_) {
    case Mode::JointVelocity:
      qd_target = qd_command_;
      break;
    case Mode::Hold:
      qd_target = kHoldGain_1_s * (q_hold_ - q());
      break;
    case Mode::TcpTwist: {
      const Matrix6d J = jacobian();
      const Matrix6d JJt =
          J * J.transpose() + kResolvedRateDamping * kResolvedRateDamping * Matrix6d::Identity();
      qd_target = J.transpose() * JJt.ldlt().solve(twist_command_);
      // Scale the whole vector so the tcp keeps its direction when a joint saturates.
      double scale = 1.0;
      for (int i = 0; i < kNumArmJoints; ++i) {
        const double vmax = params_.joints[static_cast<std::size_t>(i)].max_speed_rad_s;
        if (std::abs(qd_target(i)) > vmax) {
          scale = std::min(scale, vmax / std::abs(qd_target(i)));
        }
      }
      qd_target *= scale;
      break;
    }
  }
  qd_target = limitVelocities(limitAcceleration(qd_target));
  qd_reference_ = qd_target;
  for (int i = 0; i < kNumArmJoints; ++i) {
    btMultiBodyJointMotor* motor = joint_motors_[static_cast<std::size_t>(i)];
    motor->setVelocityTarget(qd_target(i));
    motor->setMaxAppliedImpulse(params_.joints[static_cast<std::size_t>(i)].max_torque_nm * dt);
  }

  // Fingers: proportional width control; each motor's impulse budget is the clamping force.
  const GripperParams& gr = params_.gripper;
  const double finger_speed =
      std::clamp(0.5 * gr.width_gain_1_s * (gripper_target_width_m_ - gripperWidth()),
                 -gr.max_finger_speed_m_s, gr.max_finger_speed_m_s);
  for (btMultiBodyJointMotor* motor : finger_motors_) {
    motor->setVelocityTarget(finger_speed);
    motor->setMaxAppliedImpulse(gripper_max_force_n_ * dt);
  }
  finger_gear_->setMaxAppliedImpulse(kGearMaxForceN * dt);
}

void SimArm::postStep() {
  true_wrench_ = readSensor();
  measured_wrench_ = ft_model_.measure(true_wrench_);
  const double dt = world_.settings().dt_s;
  // Negative impulse closes; report the mean of the two fingers.
  const double closing_impulse =
      -0.5 * (finger_motors_[0]->getAppliedImpulse(0) + finger_motors_[1]->getAppliedImpulse(0));
  grip_force_n_ = std::max(0.0, closing_impulse) / dt;
}

Wrench SimArm::readSensor() const {
  // Bullet's feedback: the spatial force the flange (parent) applies to the tool subtree,
  // in the tool link's COM frame (= flange axes), moment about the tool COM. The sensor reads
  // the opposite (tool on sensor), with the moment moved to the sensor origin.
  const Eigen::Vector3d f = toEigen(tool_feedback_->m_reactionForces.getLinear());
  const Eigen::Vector3d n_com = toEigen(tool_feedback_->m_reactionForces.getAngular());
  const Eigen::Vector3d com_sensor =
      geometry_.links[kToolLink].com_joint - kinematics_.T_flange_sensor().translation();
  Wrench w;
  w.head<3>() = -f;
  w.tail<3>() = -(n_com + com_sensor.cross(f));
  return w;
}

Vector6d SimArm::q() const {
  Vector6d out;
  for (int i = 0; i < kNumArmJoints; ++i) {
    out(i) = body_->getJointPos(i);
  }
  return out;
}

Vector6d SimArm::qd() const {
  Vector6d out;
  for (int i = 0; i < kNumArmJoints; ++i) {
    out(i) = body_->getJointVel(i);
  }
  return out;
}

double SimArm::gripperWidth() const {
  return body_->getJointPos(kFingerLeftLink) + body_->getJointPos(kFingerRightLink);
}

Eigen::Isometry3d SimArm::T_world_joint(int link) const {
  // Bullet's link frame sits at the COM with the joint frame's axes.
  Eigen::Isometry3d T_world_com = Eigen::Isometry3d::Identity();
  T_world_com.linear() = toEigen(body_->localFrameToWorld(link, btMatrix3x3::getIdentity()));
  T_world_com.translation() = toEigen(body_->localPosToWorld(link, btVector3(0, 0, 0)));
  return T_world_com *
         Eigen::Translation3d(-geometry_.links[static_cast<std::size_t>(link)].com_joint);
}

Eigen::Isometry3d SimArm::T_world_flange() const {
  return T_world_joint(kNumArmJoints - 1);
}

Matrix6d SimArm::jacobian() const {
  const Matrix6d J_base = kinematics_.jacobianTcp(q());
  const Eigen::Matrix3d R = T_world_base_.linear();
  Matrix6d J;
  J.topRows<3>() = R * J_base.topRows<3>();
  J.bottomRows<3>() = R * J_base.bottomRows<3>();
  return J;
}

void SimArm::appendDrawItems(std::vector<DrawItem>& items) const {
  auto add = [&items](const ShapePart& part, const Eigen::Isometry3d& T_world_joint) {
    DrawItem item;
    item.shape = part.shape;
    item.T_world_body = T_world_joint * part.T_joint_part;
    item.scale = part.scale;
    item.material.albedo_rgb = part.albedo;
    item.label = SceneLabel::Robot;
    items.push_back(item);
  };
  for (const ShapePart& part : geometry_.pedestal) {
    add(part, T_world_base_);
  }
  for (int i = 0; i < kNumLinks; ++i) {
    const Eigen::Isometry3d T = T_world_joint(i);
    for (const ShapePart& part : geometry_.links[static_cast<std::size_t>(i)].parts) {
      add(part, T);
    }
  }
}

bool SimArm::owns(const btCollisionObject* object) const {
  return !partName(object).empty();
}

std::string_view SimArm::partName(const btCollisionObject* object) const {
  if (object == nullptr) {
    return {};
  }
  if (object == pedestal_.get()) {
    return "arm";
  }
  for (std::size_t i = 0; i < colliders_.size(); ++i) {
    if (colliders_[i].get() == object) {
      return geometry_.links[i].part_name;
    }
  }
  return {};
}

}  // namespace handover::sim
