#pragma once
// Parameters of the human's behaviours, one struct per behaviour. A scenario switches a
// behaviour on by giving its block; an absent block means the human does not do that.
// Positions are in the human frame (see human_geometry.h); defaults are for the right arm and
// are mirrored for the left.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace handover::sim {

/// Always on: where the hand is held out, how fast it moves, how much it trembles.
struct HoldOutParams {
  Eigen::Vector3d palm_human{0.45, -0.15, 1.05};  ///< A hand held out toward the robot.
  double speed_mps = 0.5;                         ///< Calm reaching speed of a person.
  /// Physiological tremor: peak amplitude per axis, 8–12 Hz. 1–2 mm is typical of a still hand.
  double tremor_m = 0.0015;
};

/// Random walk around the hold-out point, sometimes away from the robot (000 §1: the weak
/// party "could move in a wrong direction"), until it settles back at `settle_at_s`.
struct WanderParams {
  double radius_m = 0.15;  ///< Goals lie within this of the hold-out point.
  double speed_mps = 0.35;
  double wrong_way_probability = 0.3;  ///< Share of goals that move away from the robot.
  double dwell_min_s = 0.4;            ///< Time between new goals, uniform in [min, max].
  double dwell_max_s = 1.2;
  double settle_at_s = 12.0;  ///< From here on the hand keeps still at the hold-out point.
};

/// The hand suddenly jumps and stays there (000 Fig. 9: at t = 8 s the error went from −120 to
/// 380 while tracking).
struct JumpParams {
  double at_s = 8.0;
  Eigen::Vector3d displacement_m{-0.10, -0.30, 0.40};  ///< ≈ 0.51 m, up and outward.
  double speed_mps = 1.5;                              ///< A fast, startled arm motion.
};

/// Looks away and lets the hand sink for a while, then comes back.
struct DistractedParams {
  double at_s = 5.0;
  double duration_s = 5.0;
  double head_yaw_rad = 1.2;                              ///< + turns to the human's left.
  Eigen::Vector3d lowered_palm_human{0.20, -0.22, 0.90};  ///< A relaxed, half-lowered arm.
  double speed_mps = 0.4;
};

/// Puts the hand behind the back (out of the camera's sight) for a while, then back (004 §5:
/// the hand-pose fallback keeps servoing briefly and aborts after a time-out).
struct HiddenParams {
  /// Seconds into the episode; with after_robot_looks, seconds after the robot's camera first
  /// faced the hand (HumanSenses::robot_camera_faces_hand).
  double at_s = 6.0;
  /// "Once the robot has seen the hand": a to-human robot first fetches the object (~20 s),
  /// so a hide at a fixed time came before the robot ever looked (population 2026: none of the
  /// 4 to-human hidden-long draws ended vision_lost; not_found, timeout or success).
  bool after_robot_looks = false;
  double duration_s = 2.0;
  double speed_mps = 0.8;
};

/// Leans the torso toward the robot (SF_body of 000 §3D must see the body come close).
struct LeanParams {
  double at_s = 6.0;
  double lean_m = 0.25;  ///< Forward travel of the shoulders; the hand comes along.
  double ramp_s = 1.5;
};

/// After the robot grips, keeps holding and drives the object along a path (000 §3E: "the
/// human would like to drive the robot toward another place").
struct DriveParams {
  struct Waypoint {
    double t_s;                ///< Since the drive started.
    Eigen::Vector3d offset_m;  ///< From the hold-out point.
  };
  double start_after_s = 0.5;  ///< After the robot's grip is felt.
  std::vector<Waypoint> path{
      {1.5, {0.0, 0.15, 0.05}}, {3.0, {-0.05, 0.10, 0.15}}, {4.5, {0.0, 0.0, 0.0}}};
  double speed_mps = 0.35;
};

enum class ReleasePolicy { AfterDelay, Never };

/// The giver (task from-human): holds the object, lets go once it feels the robot's grip.
struct GiveParams {
  ReleasePolicy release = ReleasePolicy::AfterDelay;
  double delay_s = 0.3;           ///< Grip felt → fingers open. ~0.3 s is a human reaction time.
  double grip_threshold_n = 5.0;  ///< Robot grip force that counts as felt (5 N as in 003 §IV-C).
  bool fingers_across_grasp_area = false;  ///< Fingers across the object's front (SF_hand).
  double withdraw_after_s = 1.5;  ///< After letting go, lowers the empty hand this much later.
};

/// The receiver (task to-human): open palm up, closes on contact, pulls to take.
struct ReceiveParams {
  bool closes = true;       ///< false: never grasps (keeps the hand open).
  double reaction_s = 0.3;  ///< Touch → fingers start closing.
  double pull_peak_n = 15.0;
  double pull_ramp_s = 1.0;  ///< Pull force rises linearly to the peak over this time.
  Eigen::Vector3d pull_direction{-1.0, 0.0, 0.0};  ///< Unit; toward the body.
  double take_back_m = 0.2;  ///< Once the robot lets go, brings the object this far in.
};

/// Points with the index finger at an object on the table to choose it (002 §2.2, Fig. 1: the
/// human first points at what it wants, then holds out the open hand). The hand is held beside
/// the object, thumb up, so that finger and object lie in one plane facing a camera that looks
/// across the pointing line (002 §3.3: φ = 0, finger and object equidistant from the camera).
struct PointParams {
  std::string object;  ///< Catalogue id or name; empty = the scenario's object.
  /// 002's finger inclination θ (Table 1): 180° = the finger on the line to the object; the
  /// finger is tilted up by θ − 180° (185°, 190° deviate), the hand staying where it was.
  double inclination_deg = 180.0;
  /// Fingertip → object centre, in the plane (002's d of Table 1: 100 and 150 mm). 002 measures
  /// d from the hand's centroid; ours lies ~10 cm behind the tip, where the object would be.
  double distance_m = 0.10;
  double slope_deg = 30.0;  ///< The line from the object rises this much toward the fingertip.
  /// A person's own aiming error about the line, normal with this SD, drawn once per gesture.
  double aim_sd_deg = 2.0;
  double at_s = 0.0;         ///< Starts pointing.
  double duration_s = 10.0;  ///< Points this long, then offers the open hand.
  double speed_mps = 0.4;
};

struct BehaviourParams {
  HoldOutParams hold_out;
  std::optional<GiveParams> give;  ///< Exactly one of give / receive, by the task.
  std::optional<ReceiveParams> receive;
  std::optional<WanderParams> wander;
  std::optional<JumpParams> jump;
  std::optional<DistractedParams> distracted;
  std::optional<HiddenParams> hidden;
  std::optional<LeanParams> lean;
  std::optional<DriveParams> drive;  ///< Only with give.
  std::optional<PointParams> point;  ///< Only with receive (the human chooses what it gets).
};

}  // namespace handover::sim
