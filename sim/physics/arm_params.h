#pragma once
// Dimensions, limits and masses of the simulated arm, gripper, wrist F/T sensor and camera.
// Sized like the Stäubli RX90 with a JR3 120M50A and a two-finger gripper (paper 000, §2).
//
// Kinematics (all joint frames coincide with the base frame orientation at q = 0, the
// "candle" pose with the arm straight up, as on the RX90):
//   J1 about z at the base origin, J2 about y at shoulder_height, J3 about y upper_arm above J2,
//   J4 about z (forearm roll) forearm_roll_offset above J3, J5 about y at the wrist centre
//   (forearm above J3), J6 about z at the flange (wrist_to_flange above J5).
// Positive J2/J3 lean the arm toward +x.

#include <Eigen/Core>
#include <array>
#include <numbers>

#include "engine/robot/spatial.h"

namespace handover::sim {

struct JointSpec {
  double lower_rad;
  double upper_rad;
  double max_speed_rad_s;
  double max_torque_nm;     ///< Motor limit: the velocity motor's impulse per step is this × dt.
  double max_accel_rad_s2;  ///< Braking rate when a command would run the joint into a limit.
};

/// Two parallel fingers closing along the flange y axis. Width = distance between the pads.
struct GripperParams {
  double max_opening_m = 0.10;  ///< Mechanical travel: pad distance fully open.
  /// Grip_width of Eq. 4 (000): widest object the graspability test should accept; less than
  /// the travel so the open fingers clear the object while approaching.
  double grip_width_m = 0.09;
  /// Grip_height of Eq. 4 (000): pad length along the tool axis.
  double grip_height_m = 0.05;
  double pad_thickness_m = 0.012;  ///< Along the closing axis.
  double pad_depth_m = 0.025;      ///< Across the closing axis (flange x).
  double pad_friction = 1.0;
  double finger_mass_kg = 0.05;
  double palm_length_m = 0.06;  ///< Gripper body along the tool axis, between sensor and pads.
  double palm_mass_kg = 0.5;
  double max_grip_force_n = 60.0;     ///< Commands are clamped to this.
  double max_finger_speed_m_s = 0.1;  ///< Each finger; the width changes twice as fast.
  double width_gain_1_s = 10.0;       ///< Finger velocity per metre of width error.
};

/// JR3 120M50A between flange and gripper.
struct FtSensorParams {
  double force_range_n = 100.0;
  double torque_range_nm = 10.0;
  double force_noise_sd_n = 0.02;
  double torque_noise_sd_nm = 0.002;
  double radius_m = 0.05;
  double thickness_m = 0.04;
  double mass_kg = 0.3;
};

/// Eye-in-hand RGB-D camera on the flange, beside the sensor, looking along the tool axis.
struct CameraMountParams {
  double offset_from_tool_axis_m = 0.08;  ///< Along flange -x (above the tool at home).
  double offset_along_tool_m = 0.05;      ///< Optical centre ahead of the flange face.
  double housing_mass_kg = 0.1;
};

struct ArmParams {
  double shoulder_height_m = 0.42;
  double upper_arm_m = 0.45;
  double forearm_m = 0.45;              ///< Elbow (J3) to wrist centre (J5).
  double forearm_roll_offset_m = 0.20;  ///< Elbow to the J4 bearing (only splits the links).
  double wrist_to_flange_m = 0.085;

  static constexpr double kDeg = std::numbers::pi / 180.0;
  /// RX90 limits and speeds; torques sized to hold a 1 kg payload with a wide margin.
  std::array<JointSpec, 6> joints{{
      {-160.0 * kDeg, 160.0 * kDeg, 236.0 * kDeg, 200.0, 15.0},
      {-137.5 * kDeg, 137.5 * kDeg, 200.0 * kDeg, 300.0, 15.0},
      {-142.5 * kDeg, 142.5 * kDeg, 286.0 * kDeg, 150.0, 20.0},
      {-270.0 * kDeg, 270.0 * kDeg, 401.0 * kDeg, 40.0, 30.0},
      {-105.0 * kDeg, 120.0 * kDeg, 320.0 * kDeg, 40.0, 30.0},
      {-270.0 * kDeg, 270.0 * kDeg, 580.0 * kDeg, 20.0, 40.0},
  }};
  /// Links 1..6 (turret, upper arm, elbow, forearm, wrist, flange). Lighter than the real
  /// 100 kg arm: only the gripper side matters to the sensor, and lighter links step faster.
  std::array<double, 6> link_mass_kg{8.0, 6.0, 3.0, 2.0, 1.0, 0.2};

  /// Tool horizontal toward +x (fingers closing along world y, camera above the tool), tcp at
  /// (0.55, 0, 0.55) m. Closer than 0.55 m the elbow runs into J3's 142.5° limit (see report).
  Vector6d home_q =
      (Vector6d() << 0.0, 0.05117651952350233, 2.3088367149664424, 0.0, -0.7892169076950482, 0.0)
          .finished();

  GripperParams gripper;
  FtSensorParams ft;
  CameraMountParams camera;

  /// Flange to the tcp: the middle of the pads, on the tool axis.
  double tcpOffsetM() const {
    return ft.thickness_m + gripper.palm_length_m + 0.5 * gripper.grip_height_m;
  }
};

}  // namespace handover::sim
