#pragma once
// The simulated person: torso, head with a face, two arms and hands, posed every step from the
// behaviour's intent.
//
// Physically honest where the robot can touch: the active palm is a dynamic body pulled toward
// the intended pose by a force-limited spring-damper (the arm's endpoint stiffness), so a robot
// pressing on it feels a compliant hand and the force the hand exerts is the force the wrist
// sensor reads. Torso, head and arm segments are kinematic (a person does not yield much to a
// light push) with soft contacts so touching them gives sane, non-chattering forces.
// Fingers are geometry for the cameras; holding is a force-limited fixed constraint between
// palm and object (the grip), which breaks when pulled harder than the grip strength.

#include <BulletDynamics/ConstraintSolver/btFixedConstraint.h>

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "sim/scenario/human_intent.h"
#include "sim/scenario/scenario.h"
#include "sim/world/contact_recorder.h"
#include "sim/world/rigid_body.h"

namespace handover::sim {

class SimObject;

struct HumanBodyParams {
  /// Endpoint stiffness of the arm holding the palm at its target (N/m) and its damping.
  /// ~300 N/m is a relaxed human arm: a 20 N push moves the hand ~7 cm.
  double hand_stiffness_n_per_m = 300.0;
  double hand_damping_n_s_per_m = 25.0;
  double hand_max_force_n = 80.0;  ///< What the arm can push or pull with, at most.
  double hand_rot_stiffness_nm_per_rad = 6.0;
  double hand_rot_damping_nm_s_per_rad = 0.25;
  double hand_max_torque_nm = 5.0;
  double grip_strength_n = 60.0;  ///< The grip constraint breaks beyond this (object slips out).
  double palm_mass_kg = 0.45;
  /// Soft contact of the human surfaces, per contact point (Bullet applies it per point).
  double skin_stiffness_n_per_m = 4000.0;
  double skin_damping_n_s_per_m = 60.0;
};

class HumanBody {
 public:
  HumanBody(btDynamicsWorld& world, ContactRecorder& contacts, const HumanParams& params,
            const HumanBodyParams& body = {});
  ~HumanBody();
  HumanBody(const HumanBody&) = delete;
  HumanBody& operator=(const HumanBody&) = delete;

  /// Applies the intent for the coming step: pose targets, hand spring force, fingers, grip.
  void applyIntent(const HumanIntent& intent, double dt_s, std::span<SimObject* const> objects);
  /// Puts the palm where the intent wants it, at rest (episode start).
  void placeHand(const HumanIntent& intent);
  /// Starts the episode holding `object` in the active hand (a giver), at the intended pose.
  void startHolding(SimObject& object, const HumanIntent& intent);

  /// What the human can feel, for the behaviour's next update.
  HumanSenses senses(std::span<SimObject* const> objects,
                     std::span<const btCollisionObject* const> robot_fingers) const;

  const btRigidBody& palm() const { return palm_->bt(); }
  Eigen::Isometry3d T_world_palm() const { return palm_->T_world_body(); }
  Eigen::Isometry3d T_world_head() const;
  Eigen::Isometry3d T_world_face() const;
  Eigen::Isometry3d T_world_torso() const { return torso_->T_world_body(); }
  const Eigen::Isometry3d& T_world_human() const { return params_.T_world_human; }
  double closure() const { return closure_; }
  /// Pointing with the index finger (002): where its tip is, as drawn (world, m).
  bool pointing() const { return pointing_; }
  Eigen::Vector3d p_world_index_tip() const;
  /// Object currently held by the grip; nullptr when the hand is empty.
  const SimObject* held() const { return held_; }

  /// Joint centres of the body as drawn, for a skeleton tracker's ground truth (world, m).
  struct ArmJoints {
    Eigen::Vector3d shoulder, elbow, wrist, hand;
  };
  struct Joints {
    Eigen::Vector3d head, neck, torso, hip_left, hip_right;
    ArmJoints left, right;
  };
  Joints joints() const;
  Arm activeArm() const { return arm_; }

  /// Every body part as drawn; the face texture id is set by the world once the renderer exists.
  void appendDrawItems(std::vector<DrawItem>& items, int face_texture) const;

 private:
  void attach(SimObject& object);
  /// Collisions between the active arm (upper arm, forearm) and object off or back on.
  void armIgnores(SimObject& object, bool ignore);
  void restoreArmCollisionsOnceApart();
  void release();
  void poseKinematicParts(const HumanIntent& intent);
  void driveHand();

  btDynamicsWorld& world_;
  ContactRecorder& contacts_;
  HumanParams params_;
  HumanBodyParams body_;
  Arm arm_;
  /// Body heights are the nominal person's times this (shoulder height / nominal): a short
  /// or tall person keeps the proportions.
  double stature_;

  std::unique_ptr<RigidBody> legs_, torso_, head_, neck_;
  std::unique_ptr<RigidBody> upper_arm_, forearm_;            // active arm
  std::unique_ptr<RigidBody> rest_upper_arm_, rest_forearm_;  // the other arm hangs at the side
  std::unique_ptr<RigidBody> palm_;
  /// The object the active arm does not collide with: the held one, and after the release
  /// until the two are apart.
  SimObject* arm_ignores_ = nullptr;
  std::unique_ptr<RigidBody> rest_hand_;

  Eigen::Isometry3d T_world_palm_target_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d pull_force_world_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d applied_force_world_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_velocity_world_ = Eigen::Vector3d::Zero();
  double dt_s_ = 1e-3;
  double closure_ = 0.0;
  bool fingers_across_ = false;
  bool pointing_ = false;
  int point_object_id_ = -1;

  SimObject* held_ = nullptr;
  std::unique_ptr<btFixedConstraint> grip_;
};

}  // namespace handover::sim
