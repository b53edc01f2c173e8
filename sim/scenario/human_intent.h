#pragma once
// What the world tells the human each step (HumanSenses) and what the human wants in return
// (HumanIntent). Vectors are in the human frame; the palm frame is defined in human_geometry.h.

#include <Eigen/Geometry>
#include <optional>
#include <string_view>

namespace handover::sim {

struct HumanSenses {
  bool object_touches_palm = false;      ///< An object is in contact with the palm/fingers.
  bool holds_object = false;             ///< The hand holds an object (attached by the world).
  bool robot_grips_held_object = false;  ///< The gripper closes on the object the hand holds.
  double robot_grip_force_n = 0.0;       ///< Gripper closing force on it.
  Eigen::Vector3d palm_position_human = Eigen::Vector3d::Zero();  ///< Where the palm really is.
  Eigen::Vector3d external_force_on_hand_human = Eigen::Vector3d::Zero();
  /// Centre of the object the human means to point at (it looks at it); empty when that
  /// object is not in the world or the human is not pointing.
  std::optional<Eigen::Vector3d> pointed_object_human;
  /// The robot watches the hand: its eye-in-hand camera, holding still, has had the palm within
  /// the Kinect's image and depth range for 0.1 s in a row (a person sees the robot stop and
  /// look at her hand; set by the world each step, SimWorld::step).
  bool robot_camera_faces_hand = false;
};

struct HumanIntent {
  Eigen::Vector3d palm_target_human = Eigen::Vector3d::Zero();  ///< Smooth; already within reach.
  Eigen::Quaterniond R_human_palm = Eigen::Quaterniond::Identity();  ///< See human_geometry.h.
  double closure = 0.0;  ///< 0 open … 1 fist; the world animates the fingers (stops on contact).
  bool grip = false;     ///< Hold the object in the hand; false = let go.
  Eigen::Vector3d pull_force_human = Eigen::Vector3d::Zero();  ///< Feed-forward hand force, N.
  double torso_lean_m = 0.0;  ///< Forward (+x) travel of the shoulders; the arm comes along.
  double head_yaw_rad = 0.0;  ///< 0 looks at the robot; + turns to the human's left.
  bool fingers_across_grasp_area = false;  ///< Fingers across the object's robot-facing side.
  bool reach_clamped = false;              ///< The wanted target was out of reach and was clamped.
  /// Index finger straight, the others curled, thumb tucked: pointing at `point_object_id`.
  bool pointing = false;
  int point_object_id = -1;  ///< Catalogue id of the object pointed at; −1 = none.
  std::string_view activity = "holding-out";  ///< Static label for logs and ground truth.
};

}  // namespace handover::sim
