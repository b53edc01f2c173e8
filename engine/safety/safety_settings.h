#pragma once
// Every threshold of the safety supervisor, with where it comes from. 000 §3D names the three
// safety features but gives no numbers; the numbers below are ours unless a source is named,
// and each says why.

#include <string>
#include <vector>

namespace handover::safety {

/// ISO/TS 15066 (Annex A, Table A.2): quasi-static contact limit for the hand and fingers.
/// An absolute ceiling: checkSettings() clamps every force limit to it.
inline constexpr double kHandContactCeilingN = 140.0;
/// The Kinect of 000 §2 gives no depth closer than this: a body nearer the camera is invisible.
inline constexpr double kKinectMinDepthM = 0.40;
/// The smallest SF_body limit that can still trip: a body must be seen inside it, so it must
/// lie beyond the Kinect's blind zone with a little margin (a few frames of a leaning body).
inline constexpr double kMinBodyLimitM = kKinectMinDepthM + 0.02;
/// A handover zone wider than this would swallow the torso (~0.34 m behind the palm of the
/// simulated person) and blind SF_body exactly where it matters.
inline constexpr double kMaxHandoverZoneRadiusM = 0.30;

/// The fastest approach onto a body point inside the camera limit that may go on without a
/// trip (SafetySettings::body_closing_speed_m_s can be set no higher).
inline constexpr double kMaxBodyClosingSpeedMS = 0.05;

struct SafetySettings {
  // --- SF_body (000 §3D: "the safety of the whole human body depending on the depth map").
  /// Away from the human (`near_human` false: tracking at the standoff, carrying, going home),
  /// a body point closer than this to the camera trips. Measured from the camera because that
  /// is where the depth map is measured and where the Kinect is blind below 0.40 m. 0.50 m =
  /// blind zone + 10 cm: a body coming in at 0.2 m/s (`leaning-in`: 0.30 m in 1.5 s) is seen
  /// inside the limit for ~15 frames at 30 Hz before it could vanish into the blind zone.
  /// Not used while `near_human`: at the grasp of a natural handover the simulated person's
  /// shoulder is 0.41 m from the camera (test_safety_geometry), inside any observable limit.
  double body_limit_from_camera_m = 0.50;
  /// The camera limit guards the body against the robot coming at it: it trips only while the
  /// commanded tcp velocity closes on the body point faster than this. ISO/TS 15066 §5.5.4.2.3's
  /// protective separation distance grows with the robot's speed toward the person (its S_r);
  /// a robot holding still near a body, or moving away from it, does not run into it — a body
  /// that comes in by itself is the workspace keep-out's (body_limit_from_base_m). Moving away
  /// from a close person is common: the home moves after a handover, the table view from home
  /// when the person stands near (population 2026, truth: 27 of 34 safety_body outcomes tripped
  /// here while the robot moved away from the torso). 5 mm/s (ours): in the ~0.1 s a stop takes
  /// the robot covers 0.5 mm of the 2 cm between the lowest limit and the Kinect's blind zone.
  double body_closing_speed_m_s = 0.005;
  /// Always: a body point closer than this to the robot base's vertical axis (world z through
  /// the origin) is inside the robot's workspace — the keep-out cylinder of a safety-rated
  /// zone (ISO 10218-2), seen by the depth map instead of a light curtain. Measured in the
  /// simulated person (test_safety_geometry): standing, the nearest body point outside a 0.15 m
  /// zone about the palm is ≥ 0.80 m from the axis (torso front 0.99 m, shoulder 0.89 m, the
  /// forearm 0.80 m); leaning in 0.30 m brings it to 0.52–0.61 m. 0.70 m splits the gap.
  double body_limit_from_base_m = 0.70;
  /// Radius of the handover zone, a sphere about the target (the hand, or the object in it):
  /// body points inside it are the handover itself, not an intrusion, while the phase works
  /// near the human. 0.20 m holds the hand and the wrist, not the torso (~0.3 m behind the
  /// palm in the simulated person); perception's own zone is 0.15 m (BodyProximityParams).
  double handover_zone_radius_m = 0.20;

  // --- SF_force (000 §3D: "monitors the force values, especially when the robot is moving
  // toward the human"). The magnitude of the tared external force on the tool, world frame.
  /// While the commanded tcp velocity has a component toward the human. 25 N: a quarter of the
  /// JR3's ±100 N range (000 §2), 5× the 5 N a deliberate touch takes (003's close trigger,
  /// our contact search's 3 N), and far below the 140 N hand limit of ISO/TS 15066.
  double force_limit_toward_human_n = 25.0;
  /// In free motion not toward the human (carrying, going home, tracking sideways): any
  /// contact is unexpected (004 §VI-B: a force above a contact threshold means a collision).
  double force_limit_free_n = 25.0;
  /// In a phase that pushes on purpose (`expect_contact`: contact search on the table, placing,
  /// being driven by the human's hand), when not moving toward the human. 60 N: the simulated
  /// person's grip gives way at 60 N, and it stays well inside the JR3 range.
  double force_limit_contact_n = 60.0;
  /// After an SF_force trip the tool gives way along the push (SafetyVerdict::relief_allowed,
  /// GuardedRobot::relieve) until the force has fallen to this; a rigid protective stop held
  /// the push: a person pressing on the stopped arm kept 26–31 N on the wrist for the whole
  /// stop (population 2026, truth: pop-2026-22). 12 N (ours): above the weight of the heaviest
  /// catalogue object (the 0.95 kg jar, 9.3 N), which is in the tared reading while it is
  /// held, so the relief does not sink under it; half the 25 N limit.
  double force_relief_until_n = 12.0;

  // --- Vision loss (004 §VI-A: "the speed is reduced and if the hand is not recognized for a
  // specific amount of time, the servoing loop is aborted").
  /// The time-out; 1.5 s is what the target tracker's degraded mode lasts (TargetTrackerParams).
  double vision_loss_timeout_s = 1.5;
  /// Speed scale while the target is not seen (004 gives no number; ours: half speed).
  double degraded_speed_scale = 0.5;

  // --- Watchdogs (ours).
  /// No fresh RobotState for this long trips: 50 cycles of a 1 kHz controller, 12 of our 4 ms.
  double state_stale_s = 0.05;
  /// No usable camera frame for this long trips vision_lost: SF_body and SF_hand are blind.
  /// 0.5 s = 15 frames at 30 Hz, well above the slowest detector (SIFT, ~85 ms, DESIGN.md).
  double frame_stale_s = 0.5;

  // --- Speed and separation (ISO/TS 15066 §5.5.4, simplified to a linear ramp on the
  // distance from the camera to the nearest body point outside the handover zone).
  /// Full speed at or beyond this separation. 0.80 m: 0.35 m above the stop distance, which a
  /// person walking in at 1.6 m/s (ISO 13855, the S_h of 15066) covers in ~0.2 s.
  double separation_full_speed_m = 0.80;
  /// At or below this separation the scale is `separation_min_scale`. Below the camera limit
  /// (0.50 m) and above the blind zone, so that near the human — where the camera limit gives
  /// way — the robot reaches the grasp (camera 0.40 m from the shoulder) at the slowest scale.
  double separation_stop_m = 0.45;
  /// The slowest the ramp goes (the robot must still be able to finish a handover slowly).
  double separation_min_scale = 0.25;

  // --- SF_hand (000 §3D: "if the robot is able to grasp the object without touching the
  // human fingers").
  /// When the percept cannot tell whether fingers are across the grasp area, refuse to close
  /// (no trip: there is no evidence of fingers, only no evidence of their absence).
  bool forbid_close_when_fingers_unknown = true;
};

/// Settings as the supervisor will use them, and what had to be changed to get there.
struct CheckedSettings {
  SafetySettings settings;
  /// One human-readable line per corrected value ("force_limit_contact_n 200 N clamped to the
  /// ISO/TS 15066 hand limit 140 N"); empty when the settings were fine.
  std::vector<std::string> notes;
};

/// Clamps every value into its safe range: force limits into (0, 140 N], the body limit above
/// the Kinect's blind zone, times positive, scales into [0, 1], the ramp ordered. Non-finite or
/// non-positive values fall back to the defaults. Never throws.
CheckedSettings checkSettings(const SafetySettings& wanted);

}  // namespace handover::safety
