#include "sim/physics/arm_geometry.h"

namespace handover::sim {

namespace {

const Eigen::Vector3f kArmYellow{0.85f, 0.65f, 0.12f};
const Eigen::Vector3f kArmGrey{0.75f, 0.75f, 0.72f};
const Eigen::Vector3f kAluminium{0.55f, 0.56f, 0.58f};
const Eigen::Vector3f kBlack{0.08f, 0.08f, 0.09f};

ShapePart box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half_extents,
              const Eigen::Vector3f& albedo, bool collides = true) {
  ShapePart part;
  part.shape = MeshShape::Box;
  part.T_joint_part = Eigen::Translation3d(centre) * Eigen::Isometry3d::Identity();
  part.scale = half_extents;
  part.albedo = albedo;
  part.collides = collides;
  return part;
}

/// Cylinder along the joint frame's z between z0 and z1.
ShapePart cylinderZ(double radius, double z0, double z1, const Eigen::Vector3f& albedo,
                    bool collides = true) {
  ShapePart part;
  part.shape = MeshShape::Cylinder;
  part.T_joint_part =
      Eigen::Translation3d(0.0, 0.0, 0.5 * (z0 + z1)) * Eigen::Isometry3d::Identity();
  part.scale = {radius, radius, 0.5 * (z1 - z0)};
  part.albedo = albedo;
  part.collides = collides;
  return part;
}

/// Solid-box inertia of the parts' bounding box about its centre: good enough for a
/// velocity-controlled arm, and always a valid (positive) inertia.
BodyGeometry body(std::string_view name, double mass_kg, std::vector<ShapePart> parts) {
  Eigen::AlignedBox3d bounds;
  for (const ShapePart& part : parts) {
    const Eigen::Vector3d c = part.T_joint_part.translation();
    bounds.extend(c + part.scale);
    bounds.extend(c - part.scale);
  }
  BodyGeometry out;
  out.part_name = name;
  out.mass_kg = mass_kg;
  out.com_joint = bounds.center();
  const Eigen::Vector3d s = bounds.sizes();
  out.inertia_diag = mass_kg / 12.0 *
                     Eigen::Vector3d(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(),
                                     s.x() * s.x() + s.y() * s.y());
  out.parts = std::move(parts);
  return out;
}

}  // namespace

ArmGeometry makeArmGeometry(const ArmParams& p) {
  ArmGeometry g;
  const double h = p.shoulder_height_m;
  g.pedestal = {cylinderZ(0.12, 0.0, 0.22, kArmGrey)};

  const auto& m = p.link_mass_kg;
  // Joint frames: J1 at the base origin, J2 at the shoulder, J3 at the elbow, J4 on the
  // forearm, J5 at the wrist centre, J6 at the flange (see arm_params.h).
  g.links[0] = body("arm", m[0], {cylinderZ(0.10, 0.22, h + 0.08, kArmYellow)});
  g.links[1] = body("arm", m[1],
                    {box({0.0, 0.0, 0.5 * p.upper_arm_m},
                         {0.055, 0.065, 0.5 * p.upper_arm_m + 0.06}, kArmYellow)});
  const double roll = p.forearm_roll_offset_m;
  g.links[2] =
      body("arm", m[2],
           {box({0.0, 0.0, 0.5 * roll - 0.02}, {0.05, 0.06, 0.5 * roll + 0.03}, kArmYellow)});
  const double to_wrist = p.forearm_m - p.forearm_roll_offset_m;
  g.links[3] = body("arm", m[3], {cylinderZ(0.045, 0.0, to_wrist - 0.04, kArmYellow)});
  g.links[4] = body("arm", m[4], {box({0.0, 0.0, 0.01}, {0.04, 0.045, 0.05}, kArmGrey)});
  g.links[5] = body("arm", m[5], {cylinderZ(0.035, -0.03, 0.0, kArmGrey)});

  // Sensor + gripper body + camera, rigid on the flange. Frame = flange frame.
  const GripperParams& gr = p.gripper;
  const double s_top = p.ft.thickness_m;
  const double palm_end = s_top + gr.palm_length_m;
  const double palm_half_y = 0.5 * gr.max_opening_m + gr.pad_thickness_m + 0.008;
  const double cam_x = -p.camera.offset_from_tool_axis_m;
  const double cam_z = p.camera.offset_along_tool_m;
  std::vector<ShapePart> tool = {
      cylinderZ(p.ft.radius_m, 0.0, s_top, kAluminium),
      box({0.0, 0.0, 0.5 * (s_top + palm_end)}, {0.04, palm_half_y, 0.5 * gr.palm_length_m},
          kArmGrey),
      // Camera housing beside the sensor; its bracket is visual only.
      box({cam_x, 0.0, cam_z - 0.01}, {0.015, 0.045, 0.02}, kBlack),
      box({0.5 * (cam_x - p.ft.radius_m), 0.0, cam_z - 0.02},
          {0.5 * (-cam_x - p.ft.radius_m), 0.012, 0.008}, kAluminium, false),
  };
  // Lens: visual only, at the optical centre.
  ShapePart lens = cylinderZ(0.008, cam_z + 0.008, cam_z + 0.012, kAluminium, false);
  lens.T_joint_part.translation().x() = cam_x;
  tool.push_back(lens);
  g.links[kToolLink] =
      body("gripper", p.ft.mass_kg + gr.palm_mass_kg + p.camera.housing_mass_kg, std::move(tool));

  // Fingers: one pad each, joint frame at the pad centre. At joint position 0 the inner faces
  // meet on the tool axis; each finger's joint position is half the width.
  const Eigen::Vector3d pad_half(0.5 * gr.pad_depth_m, 0.5 * gr.pad_thickness_m,
                                 0.5 * gr.grip_height_m);
  const double pad_z = palm_end + 0.5 * gr.grip_height_m;
  g.finger_left_origin_flange = {0.0, 0.5 * gr.pad_thickness_m, pad_z};
  g.finger_right_origin_flange = {0.0, -0.5 * gr.pad_thickness_m, pad_z};
  g.links[kFingerLeftLink] =
      body("finger_left", gr.finger_mass_kg, {box(Eigen::Vector3d::Zero(), pad_half, kBlack)});
  g.links[kFingerRightLink] =
      body("finger_right", gr.finger_mass_kg, {box(Eigen::Vector3d::Zero(), pad_half, kBlack)});
  return g;
}

}  // namespace handover::sim
