#pragma once
// Step-zone visual tracking (000 §3C, Eq. 6, Fig. 9) and the approach rule that keeps a safety
// distance in z until the hand is stable.
//
// 000 does not command the robot's speed from the error directly: the robot "will control
// motion steps of the robot. Whenever the target point is farther, the robot will move toward
// it with a greater step" — the error is sorted into zones and each zone has a step per control
// cycle; zone 0 (|error| < 2 cm) means "arrived", step 0. A velocity-controlled arm gets the
// step spread over the cycle it belongs to (step / cycle_s).

#include <Eigen/Core>
#include <array>
#include <limits>

namespace handover::control {

/// One tracking zone: errors below max_error_m (and above the previous zone's) move by step_m.
struct StepZone {
  double max_error_m;
  double step_m;  ///< Displacement per control cycle.
};

struct StepZoneSettings {
  /// Ordered by max_error_m; the last zone must be unbounded. Zone 0 < 2 cm with step 0 is 000
  /// §3C ("zone0 (visual error is less than 2cm)"). 000 Fig. 9 shows small, middle and large
  /// step zones but gives no numbers; ours keep every step below the width of zone 0 (4 cm
  /// across) so the error cannot jump over it, and the large step (0.45 m/s at 30 Hz) follows
  /// a calm hand (0.5 m/s, docs/scenarios.md) without exceeding what is safe beside a person.
  std::array<StepZone, 4> zones{{{0.02, 0.0},
                                 {0.06, 0.003},
                                 {0.15, 0.008},
                                 {std::numeric_limits<double>::infinity(), 0.015}}};
  /// The control cycle a step belongs to: 30 Hz (004 §VII, control at 30 Hz; the Kinect rate).
  double cycle_s = 1.0 / 30.0;
};

/// Index of the zone that holds |error_m| (0 = arrived). Negative errors count by magnitude.
int zoneOf(const StepZoneSettings& settings, double error_m);
/// The step (m per cycle) of the zone holding |error_m|.
double stepOf(const StepZoneSettings& settings, double error_m);

/// 000 Eq. 6: Err = Obj_c − Cam, the tracking point's offset from the desired image point, here
/// in metres in the camera's optical x–y plane (position-based, as 000 states it in mm).
Eigen::Vector2d trackingError(const Eigen::Vector3d& p_camera_target,
                              const Eigen::Vector2d& p_camera_desired_xy);

/// The displacement for this cycle in the camera x–y plane: along the error, with the step of
/// the zone of |error|, never longer than the error itself (no overshoot in one step).
Eigen::Vector2d stepZoneDisplacement(const StepZoneSettings& settings,
                                     const Eigen::Vector2d& error_m);
/// The same as a velocity: displacement / cycle_s (m/s).
Eigen::Vector2d stepZoneVelocity(const StepZoneSettings& settings, const Eigen::Vector2d& error_m);

/// The approach rule of 000 §3C: "a safety distance in z direction between the robot hand and
/// the human hand should be always kept. The robot will not move toward the human hand in z
/// direction ... until it ensures that the human hand doesn't move anymore. When the human hand
/// is in a stable position and after the robot has already tracked it successfully, the robot
/// system will start moving toward the human hand in z direction."
struct ApproachSettings {
  /// Where the target sits in the camera frame when the tcp is on it (from the camera mount;
  /// the caller's arm model knows it). x,y is Eq. 6's desired point, z the final depth.
  Eigen::Vector3d p_camera_at_grasp = Eigen::Vector3d::Zero();
  /// Extra depth kept in front of the target while the hand is not stable (000 §3C; the value
  /// is ours: well outside the reach of a hand tremor or a small jerk).
  double safety_distance_m = 0.25;
  /// Below zone 0 the z approach goes on with this step until within arrive_tolerance_m.
  double final_step_m = 0.002;
  /// 004 §VI-A: the servoing stops when the distance falls below 5 mm.
  double arrive_tolerance_m = 0.005;
};

enum class ApproachStage {
  Tracking,     ///< Following in x,y at the safety distance (hand moving or not yet centred).
  Approaching,  ///< Hand stable and centred (zone 0): moving in z toward the grasp depth.
  Arrived,      ///< Centred and at the grasp depth within the tolerance.
};

struct ApproachCommand {
  Eigen::Vector3d v_camera = Eigen::Vector3d::Zero();  ///< Commanded velocity, camera frame.
  Eigen::Vector2d error_xy_m = Eigen::Vector2d::Zero();
  double error_z_m = 0.0;  ///< Target depth minus the depth wanted in this stage.
  int zone_xy = 0;
  ApproachStage stage = ApproachStage::Tracking;
};

/// One cycle of the approach: x,y by the step zones always; z regulated to the safety depth
/// while the hand is not stable, held while it is stable but not yet centred, and stepped to
/// the grasp depth once it is stable and centred.
ApproachCommand approachStep(const StepZoneSettings& zones, const ApproachSettings& settings,
                             const Eigen::Vector3d& p_camera_target, bool hand_stable);

}  // namespace handover::control
