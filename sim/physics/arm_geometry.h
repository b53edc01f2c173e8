#pragma once
// Shapes, masses and colours of the arm's bodies, in each body's joint frame. One description
// feeds both Bullet's collision shapes and the renderer's DrawItems, so what the cameras see is
// what the physics touches.

#include <Eigen/Geometry>
#include <array>
#include <string_view>
#include <vector>

#include "sim/physics/arm_params.h"
#include "sim/render/draw_item.h"

namespace handover::sim {

struct ShapePart {
  MeshShape shape = MeshShape::Box;
  Eigen::Isometry3d T_joint_part = Eigen::Isometry3d::Identity();
  Eigen::Vector3d scale{1.0, 1.0, 1.0};  ///< DrawItem convention: half-extents / radii.
  Eigen::Vector3f albedo{0.7f, 0.7f, 0.7f};
  bool collides = true;  ///< False for purely visual details.
};

struct BodyGeometry {
  std::string_view part_name;  ///< "arm", "gripper", "finger_left", "finger_right".
  double mass_kg = 0.0;
  Eigen::Vector3d com_joint = Eigen::Vector3d::Zero();     ///< Centre of mass in the joint frame.
  Eigen::Vector3d inertia_diag = Eigen::Vector3d::Zero();  ///< About the COM, joint-frame axes.
  std::vector<ShapePart> parts;
};

/// Bullet link order: 0..5 the joints J1..J6, 6 the sensor + gripper body (fixed to the
/// flange), 7 the left finger (+y), 8 the right finger (-y).
constexpr int kNumArmJoints = 6;
constexpr int kToolLink = 6;
constexpr int kFingerLeftLink = 7;
constexpr int kFingerRightLink = 8;
constexpr int kNumLinks = 9;

struct ArmGeometry {
  std::vector<ShapePart> pedestal;  ///< Static, in the base frame.
  std::array<BodyGeometry, kNumLinks> links;
  /// Pad centre of each finger at joint position 0 (pads touching), in the flange frame.
  Eigen::Vector3d finger_left_origin_flange;
  Eigen::Vector3d finger_right_origin_flange;
};

ArmGeometry makeArmGeometry(const ArmParams& params);

}  // namespace handover::sim
