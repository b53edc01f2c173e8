#pragma once
// Every threshold and gain of the engine in one place, with the paper's value as the default
// and the paper named where it comes from (DESIGN.md: "Thresholds and gains live in one
// settings structure").

#include "engine/control/admittance.h"
#include "engine/control/close_trigger.h"
#include "engine/control/guarded_descent.h"
#include "engine/control/hand_stability.h"
#include "engine/control/line_of_sight.h"
#include "engine/control/servo.h"
#include "engine/control/step_zones.h"
#include "engine/control/tap_detector.h"
#include "engine/control/wrist_force.h"
#include "engine/safety/safety_settings.h"
#include "engine/vision/tracking/target_tracker.h"

namespace handover::task {

struct PhaseTimeouts {
  double find_s = 20.0;   ///< Finding the target (object on the table, hand or object held out).
  double track_s = 30.0;  ///< Tracking until the hand is stable and centred.
  /// Approach in z to the grasp: ~0.35 m at <= 0.1 m/s, slowed to a quarter near the body
  /// by the separation monitor.
  double approach_s = 15.0;
  double grasp_s = 3.0;  ///< Closing and feeling the grip.
  double interact_s =
      20.0;  ///< Waiting for the human to let go / to take (never-releases ends here).
  double transport_s = 20.0;
  /// The "home" moves at an episode's end (ours; the catalogue's take 2.4–5.2 s).
  double home_s = 15.0;
  /// The safe end's stop: the arm at rest (ours; the catalogue's stops take 0.3 s, the least
  /// SafeEndSettings::stop_min_s allows).
  double stop_s = 5.0;
};

/// FindTargetPhase: when the view pose counts as reached and what makes a target found.
struct FindSettings {
  /// Judge only from the view pose, within this of it (ours): on the way there the target is
  /// seen obliquely or cut by the image border, and 000 Eq. 4 measures a cut object as narrower
  /// or wider than it is.
  double at_view_m = 0.03;
  /// Or, this long into the phase, the tcp slower than at_view_still_m_s: as close as the arm
  /// gets to the view (ours).
  double at_view_after_s = 3.0;
  double at_view_still_m_s = 0.01;
  /// Sightings in a row from the view that make a target (ours): one frame's false match
  /// (docs/vision.md) is not a target (003 §III-B likewise asks 5 consecutive frames of its
  /// handoff pose).
  int sightings = 5;
  /// Looking again for a hand seen before: the view moves to where the body tracker says the
  /// hand went once that is this far from the view taken (ours).
  double relook_move_m = 0.05;
};

/// lookingDownAt: find-hand and track-hand look down at a receiver's hand held below what the
/// level camera sees. The tcp tracks from no lower than
/// WorkcellGeometry::lowest_track_tcp_z_m (0.76 m) with the camera 8 cm above it; a palm held at
/// 0.55–0.60 m, 0.4–0.5 m ahead, lay 25–30° below the optical axis, outside the Kinect's 24.6°
/// half view (240 px at 525 px focal length): find-hand timed out on every such hand
/// (population 2026: 6 not_found of 6). From-human keeps the level view: find-object judges
/// 000 Eq. 4's sizes from it, and track-object pitched down fixed two low held objects that
/// left the image (pop-2026-232, 321) but broke two approaches (1, 341).
struct LookDownSettings {
  /// The hand at most this far below the optical axis (ours): 10° inside the half view, room
  /// for the palm around the hand's centre and the body tracker's noise.
  double within_rad = 15.0 * std::numbers::pi / 180.0;
  /// The pitch at most (ours): the wrist's range at the tracking height, and the held object
  /// kept from tipping far.
  double max_pitch_rad = 30.0 * std::numbers::pi / 180.0;
  /// A view already taken is aimed again once the pitch it wants differs by more than this.
  double reaim_rad = 3.0 * std::numbers::pi / 180.0;
};

/// TrackPhase: centred on the target before the approach (000 §3C: only once the hand "doesn't
/// move anymore" and the robot tracks it).
struct TrackSettings {
  /// Centred: step zone 0 in the camera's x–y plane (000 Eq. 6) and within this of the safety
  /// distance along its z (ours)…
  double centred_z_m = 0.03;
  /// …for longer than this, with the hand stable (HandStabilitySettings) and seen (ours).
  double centred_s = 0.2;
  /// Tracking starts with the tcp nearer the target than this (back from a failed close or an
  /// approach; tracking itself keeps tracking_standoff_m + grasp depth, 0.42 m): it backs off
  /// along the tool axis to the tracking distance first, the fingers opened only clear of the
  /// object (ours: the open fingers reach 5 cm to each side of the tcp and the pads 2.5 cm ahead
  /// of it, so within 10 cm they are at the object; farther, an approach the hand left, the
  /// tracking's own step zones take the tcp back as before).
  double back_off_within_m = 0.10;
};

/// ApproachPhase's waypoints and tolerances.
struct ApproachPhaseSettings {
  /// Onto a palm more than this above the tcp (to-human tracks it from beside, level with it):
  /// up to the over-palm height first, at the tracking distance (ours).
  double rise_first_above_m = 0.03;
  /// The rise, and the back-off after a blocked approach, are waypoints: reached within this
  /// (ours).
  double waypoint_m = 0.01;
  /// The back-off ends this long before the phase's time-out at the latest, so the retry is
  /// not lost to the time-out (ours).
  double back_off_before_timeout_s = 0.5;
  /// SF_hand guards the close from this far short of the grasp (ours).
  double guard_close_within_m = 0.04;
  /// Over the palm: arrived within this (ours); onto-palm then lowers the object.
  double over_palm_arrive_m = 0.004;
};

/// ClosePhase: when the grip is judged (003 §IV-C: a fist is a failed handoff).
struct ClosePhaseSettings {
  /// The fingers close for at least this long before the grip is judged (ours).
  double settle_s = 0.4;
  /// Settled: the motor effort above this share of grip_force_n says the fingers press on
  /// something (ours)…
  double pressing_fraction = 0.5;
  /// …or they stopped closed, narrower than this (ours).
  double closed_width_m = 0.003;
  /// The pads close with at most this force per finger until they are within
  /// wider_than_object_m of the object's widest side (TaskSpec's object), the grip's force from
  /// there; stopped wider (the motor effort over pressing_fraction of it) for longer than
  /// blocked_s, they are on something else — the hand that holds the object — and open. Ours:
  /// 5 N is 003 §IV-C's deliberate touch, a quarter of the grip, and moves the 50 g fingers at
  /// their full speed; the catalogue's closes stop within 1.5 mm of the object's narrower side
  /// (truth), 1 cm leaves vision's error room; 0.1 s is 25 cycles of a stalled motor.
  double light_force_n = 5.0;
  double wider_than_object_m = 0.01;
  double blocked_s = 0.1;
  /// Pressing, but stopped narrower than the object's narrowest side (TaskSpec's object) by
  /// more than this: the objects are rigid, so what the pads squeeze is soft — the hand that
  /// holds the object (000 §3E SF_hand: the robot never closes on the hand). The pads open
  /// and the grasp is tried again higher. Ours: truth closes stop within 1.5 mm of the
  /// object's side (above); 3 mm more is the pads' and the objects' tolerance.
  double narrower_than_object_m = 0.003;
  /// The same for a round object ("cylinder"): flat pads close on its side along a line, where
  /// the pressure is far higher than on a face, and stop narrower than its diameter with
  /// nothing but the object between them. Measured (population 2026, truth, the simulator's
  /// contacts at the end of each close: the fingers on the object only, none on the hand): the
  /// pill bottle (4.5 cm) 37.5–44.4 mm, the spice jar (5 cm) 44.9–48.1 mm, the blue mug (7.8 cm)
  /// 74.0–78.0 mm — up to 7.5 mm under; with 3 mm, seven draws (pop-2026-2, -81, -95, -213,
  /// -386, -463 and -462, whose 13 mm short grasp stopped 9 mm under) opened on the object four
  /// times and ended `dropped`. Ours: 8 mm; the giver's palm alone (2.8 cm) is 17 mm or more
  /// under every round catalogue object.
  double narrower_than_round_object_m = 0.008;
};

/// MovePhase: to a pose computed on entry, at one of the move speeds of EngineSettings.
struct MoveSettings {
  /// α of 004 Eq. 2 (ours): the speed cap shapes the move; the gain only ends it crisply.
  double gain_1_s = 4.0;
  /// Arrived within this position and this angle (ours).
  double arrive_m = 0.005;
  double arrive_rad = 0.05;
  /// MovePhase::kWristToCentre turns the wrist to its other branch (in joints, J1–J3 still)
  /// only if the tool, with the held object, tilts no more than this on the way (ours: what a
  /// held cup or box bears without its contents shifting much; the turn after the lift tilts it
  /// by |J5|, 8–23° in population 2026).
  double wrist_turn_max_tilt_rad = 30.0 * std::numbers::pi / 180.0;
};

/// ReleasePhase (and the safe end's let-go): the fingers are clear of the object once they
/// have opened past this share of open_width_m, at least this long after the command (ours).
struct ReleaseSettings {
  double min_s = 0.5;
  double open_fraction = 0.8;
};

/// From-human, WaitReleasePhase (000 §3E): the admittance while both hold, and the gentle pull
/// toward the robot that tells whether the human still holds.
struct WaitReleaseSettings {
  /// The probe's speed. A holding hand balances it with D·v of the admittance (20 N·s/m ×
  /// 0.08 m/s = 1.6 N, the holding force); a hand that let go does not resist at all (ours).
  double probe_speed_m_s = 0.08;
  double damping_ns_m = 20.0;  ///< The admittance while both hold (low: easy to drive; ours).
  /// Follow a driving hand up to this fast (ours): the human leads here, at a person's calm pace
  /// (docs/scenarios.md: drives at 0.35 m/s); a slower robot would be dragged, with the force of
  /// the lag on the person's hand.
  double max_follow_speed_m_s = 0.4;
  /// Free once the probe has travelled this far (ours)…
  double probe_travel_m = 0.02;
  /// …this long into the phase (ours)…
  double settle_s = 0.3;
  /// …with less than this share of the holding force against the probe, and less than
  /// horizontal_fraction of it horizontally at all (the object's weight is vertical; a driving
  /// hand pushes harder, in any direction) (ours)…
  double resisting_fraction = 0.5;
  double horizontal_fraction = 2.0;
  /// …and the gripper carrying more than this share of the object's weight: a hand that still
  /// holds bears part of it, even while it drives the object around (000 §3E: "no applied
  /// force"; the share ours).
  double carried_weight_fraction = 0.8;
};

/// To-human, WaitTakePhase (000 §3E, 002).
struct WaitTakeSettings {
  /// The admittance's damping times this (ours): follow the taking hand only slowly, it must
  /// feel the object.
  double damping_factor = 3.0;
  /// No tap counts before this long on the palm (ours): the palm taking the object's weight is
  /// itself a rise of the upward force. A pull (along the home tool axis) counts at once.
  double settle_s = 0.5;
  /// Or the person has drawn the object this far toward themselves (along the home tool axis,
  /// since wait-take began) and still pulls with at least drawn_min_pull_n (ours): a weak pull
  /// never reaches release_pull_n against a compliant robot, because the taking arm's own
  /// stiffness takes up the pull as the hand moves (population draws pulling 6–10 N: all
  /// timed out, the wrist reading 1.5–3.5 N while the hand drew the object 1.5 cm in 5 s).
  /// 2 cm is four times the hand's tremor and the tracking noise; 1 N is twice the wrist's
  /// noise after the in-air reading is subtracted.
  double drawn_release_m = 0.02;
  double drawn_min_pull_n = 1.0;
};

/// To-human, the table pick's waypoints (over-object, to-object).
struct TablePickSettings {
  /// Over the object within this is near enough (ours): the touch starts 3 cm above the top and
  /// the body covers 4.5 cm of it.
  double over_object_m = 0.01;
  /// To-object goes back at height first, a waypoint only: within this of it the body is
  /// behind the near face, and down may begin (ours).
  double back_waypoint_m = 0.01;
  /// In front of the object: arrived within this (ours); approach-object then goes in.
  double in_front_m = 0.004;
  /// A hand of the person (the body tracker's, either arm) nearer the object than this is at
  /// the object — pointing at it (002), reaching for it, touching it — or over it, in the lift's
  /// way (measured from the vertical segment from the object up to the lift's height), and the
  /// robot does not go there: over-object, touch-object, to-object and approach-object hold still
  /// until it has left (ISO/TS 15066 §5.5.4: no motion toward a person inside the protective
  /// separation). Ours,
  /// from what lies around the two points: the fingers reach ~0.10 m from the tracked hand's
  /// centre (the index fingertip lies 0.10 m ahead of it, docs/scenarios.md, Pointing); the
  /// gripper's parts reach ~0.10 m from the grasp point (the body 0.085 m behind the tcp,
  /// touch_object_past_near_face_m, the open pads 0.05 m to each side: √(0.085² + 0.05²)); so the
  /// two touch from 0.20 m; the tracker's noise (2 cm per axis and frame) adds ~0.035 m on a
  /// distance: 0.25 m. Measured in the catalogue (truth, from the task object's centre and the
  /// segment above it): the pointing hand lies 0.18–0.22 m from the red cube, and the hand it then
  /// holds out 0.08 m from the segment (0.22 m over the cube); receivers hold their hands out
  /// 0.35 m from it (the wandering one comes to 0.23–0.32 m).
  double hand_clearance_m = 0.25;
  /// …and it has left once no hand was that near for this long (ours): 15 frames of the 30 Hz
  /// tracker, so one noisy frame does not let the robot go (003 §III-B asks 5 frames in a row of
  /// its handoff pose).
  double hand_clear_s = 0.5;
};

/// The safe end (after a failure or a cancel).
struct SafeEndSettings {
  /// Stop: at rest once the joint speeds' norm is below this, at least this long into the stop
  /// (ours; the stop gets its own 0.3 s after a cancel, test_phase_runner).
  double still_rad_s = 0.01;
  double stop_min_s = 0.3;
  /// Let-go: the gripper carries more than this share of the object's weight (objects heavier
  /// than min_weight_n): the human has let go after all, and opening would drop it (ours).
  double carried_weight_fraction = 0.7;
  double min_weight_n = 0.5;
};

/// The moves relative to where the tool is or what it holds (ours unless said): how far each
/// backs away, lifts and clears. The workcell's own poses are in resources/workcell.json.
struct WaypointSettings {
  /// Backing away from a hand (to-human's back-off, the safe end's back-away): along the tool
  /// axis, and up a little, away from a hand below.
  double back_away_m = 0.15;
  double back_away_up_m = 0.05;
  /// From-human's lift: up from the grasp, with the object, before carrying it.
  double lift_with_object_m = 0.10;
  /// From-human's carry ends with the object's bottom this far over the place's surface.
  double over_place_m = 0.05;
  /// From-human's clear, after the release on the place: back along the tool axis and up.
  double clear_back_m = 0.10;
  double clear_up_m = 0.08;
  /// To-human's lift off the table starts this far back from the grip (the fingertips clear).
  double lift_off_table_back_m = 0.05;
  /// To-human's to-object ends this far in front of the grip: the fingertips 5.5 cm in front of
  /// the near face.
  double in_front_of_object_m = 0.10;
  /// To-human, over-palm: the tracked palm point lies this far under the palm's surface
  /// (ours, for the skin palm point), and the object's bottom goes this far over the surface.
  double palm_point_below_surface_m = 0.015;
  double over_palm_clearance_m = 0.03;
  /// To-human: the palm is watched and tracked from this far beside it along the image's x.
  /// Ours, measured: the held object fills the lower middle of the eye-in-hand view (the juice
  /// box: rows 245–480 and columns 180–460 of 640 × 480, natural-receiver's frames), so a palm
  /// below the camera hides behind it; 17 cm aside, level with the palm, puts it at column
  /// ~100 and row ~345, clear of the object.
  double beside_palm_m = 0.17;
};

struct EngineSettings {
  EngineSettings() {
    // SF_body's camera limit sits at the lowest the Kinect can observe (0.40 m + 2 cm), not at
    // a distance chosen for one person: measured with the catalogue's person 1.1 m from the
    // base, home has the camera ~0.50 m from a giver's torso and the table view sees the
    // receiver's arm at ~0.44 m. The workspace keep-out (0.70 m from the base axis) is what
    // catches a body leaning in, wherever the person stands.
    safety.body_limit_from_camera_m = safety::kMinBodyLimitM;
    // 003 §IV-C's "stationary at the target": at the target within the 004 §VI-A 5 mm, not
    // merely slow near it (the separation monitor slows the final approach near the body).
    close.at_target_m = 0.004;
    close.stationary_speed_m_s = 0.003;
    // The supervisor's vision-loss trip is the backstop behind the phases' own handling: the
    // tracker degrades for 1.5 s (004 §VI-A), then the tracking phase stops and looks again.
    // A phase still moving on an unseen target 0.5 s after that trips.
    safety.vision_loss_timeout_s = tracker.max_degraded_s + 0.5;
  }
  /// The engine's control cycle. 004 §VII runs its servo at 30 Hz and BHR-02 at 3 ms; ours is
  /// 4 ms so force reacts within a few ms while vision arrives at 30 Hz.
  double control_period_s = 0.004;
  /// Frame arrival → percept usable: the detectors' time (docs/vision.md, ~5–80 ms), modelled
  /// so the lock-step simulation sees vision as late as a real robot does.
  double vision_processing_s = 0.03;

  control::ServoSettings servo;
  control::StepZoneSettings zones;
  control::ApproachSettings approach;
  control::HandStabilitySettings stability;
  control::WristForceSettings wrist_force;
  control::AdmittanceSettings admittance;
  /// 004 §VI-B: an unexpected contact (above ZeroForcePrioritySettings' 5 N) suspends the
  /// phase's motion and the tool yields along the force with `admittance` (CommandPipeline).
  bool zero_force_loop = true;
  control::ZeroForcePrioritySettings zero_force;
  control::CloseTriggerSettings close;
  control::LineOfSightSettings line_of_sight;  ///< The approach below the depth sensor's range.
  control::TapDetectorSettings tap;
  vision::TargetTrackerParams tracker;
  safety::SafetySettings safety;
  PhaseTimeouts timeouts;
  // The phases' own thresholds, tolerances and times (engine/task/phases_*.cpp).
  FindSettings find;
  LookDownSettings look_down;
  TrackSettings track;
  ApproachPhaseSettings approach_phase;
  ClosePhaseSettings close_phase;
  MoveSettings move;
  ReleaseSettings release;
  TablePickSettings table_pick;
  WaypointSettings waypoints;
  SafeEndSettings safe_end;

  /// Tries again (back to tracking) this often per episode before giving up.
  int max_retries = 6;
  /// Target lost while tracking: the robot holds still; after this long it looks again from
  /// the watch pose, and the find phase's time-out then ends the episode as vision_lost
  /// (004 §VI-A: "abort after a time-out"). Degraded servoing itself ends after the
  /// tracker's 1.5 s (TargetTrackerParams::max_degraded_s).
  double lost_hold_s = 1.0;
  /// While tracking, a target this far from the body tracker's hand is not the hand or what it
  /// holds: perception looks for candidates about the hand instead (as the find phase does, and
  /// with VisionPerceptionSettings::expected_gate_m's and TargetTrackerParams::max_offset_m's
  /// 0.25 m: the tallest graspable object's grasp point, near its top, lies ~0.15 m from the
  /// palm).
  double track_off_hand_m = 0.25;
  /// During the blind approach the body tracker's hand moving this far means the hand moved:
  /// back to tracking rather than closing on air.
  double approach_hand_moved_m = 0.08;
  /// The approach met something (force along the tool axis, 003 §IV-C's 5 N) while still this
  /// far short of its goal: the object cannot be between the pads yet — their tips hit what
  /// blocks the grasp (the giver's hand just below a short mug's free top band). The robot
  /// does not close on the hand (003 §VI: subjects "didn't like that the robot pushed against
  /// their hand"): it backs off and tries a grasp clear of it (003 §IV-A's planner wants a
  /// collision-free path to the object). A legitimate push into the gripper (003 §IV-C) comes
  /// only with the object between the pads, at the goal.
  double blocked_short_of_goal_m = 0.012;
  /// Each blocked approach raises the next grasp by this: the pads (2.5 cm deep across the
  /// closing axis, arm_params.h) move up off the hand's edge onto the object's free top band.
  /// Ours: the blue mug leaves 3.4 cm above the hand for the 2.5 cm pads; 1.6 cm centres them.
  double blocked_grasp_raise_m = 0.016;
  /// At most this much in all: higher, the pads' upper edge would leave a short object's top
  /// (the perceived grasp point lies 3 cm below it; the 9 cm cyan cup keeps 1.5 mm).
  double max_grasp_raise_m = 0.016;
  /// From the human: the giver's hand reaches this far above the body tracker's hand joint (the
  /// Kinect's HAND joint, the middle of the palm): half an adult's hand breadth, 8–9 cm (ours,
  /// from anthropometry). A short object held by its lower part has the hand's edge there.
  double giver_hand_half_breadth_m = 0.042;
  /// …and a grasp pitched down over that edge keeps the gripper this far above it (ours: the
  /// skeleton's hand joint is low-pass filtered, EngineSettings gives it no noise bound).
  double over_hand_clearance_m = 0.003;
  /// A pitched grasp only where the wrist stays this far inside the arm's full stretch (ours:
  /// the RX90's elbow straightens into a singularity, where the resolved-rate law crawls).
  double stretch_margin_m = 0.03;
  double grip_force_n = 20.0;  ///< Clamping force per finger.
  double open_width_m = 0.10;  ///< Fully open.
  /// Distance in front of the target the tcp keeps while tracking (000 §3C safety distance):
  /// the camera then sees the target at ≥ 0.45 m, beyond the Kinect's 0.4 m minimum.
  double tracking_standoff_m = 0.40;
  double approach_speed_m_s = 0.10;  ///< Final approach toward the human.
  /// To-human's over-palm, within the handover zone about its goal (SafetySettings::
  /// handover_zone_radius_m, where the separation monitor no longer counts the person's body
  /// points and so no longer slows the robot): the held object can meet the person's torso or
  /// forearm there, not only the palm. Stiff parts: 5 → 25 N in 20–30 ms at 0.10 m/s, and the
  /// arm needs ~4 mm to stop from 0.10 m/s (population 2026, truth: pop-2026-22, -94, -146, the
  /// held object against the chest or forearm, 27–36 N). At 0.05 m/s the stop takes ~1 mm
  /// (ISO/TS 15066 §5.5.5: the speed bounds the transient contact force). Ours. A cap on the
  /// speed as sent (PhaseCommand::max_sent_speed_m_s), not multiplied by the separation scale:
  /// that already slows most over-palm approaches to 0.025–0.05 m/s near the body, and both
  /// together timed them out (pop-2026-65, -159: 9.5 s → over 15 s).
  double over_palm_zone_speed_m_s = 0.05;
  /// Final approach's α (004 Eq. 2): reaches the 5 mm of 004 §VI-A within ~1 s even when the
  /// separation monitor scales the speed to a quarter.
  double approach_gain_1_s = 6.0;
  /// The approach ends this close to its goal (by the engine's model); 004 §VI-A stops at
  /// 5 mm, we go on to 0.5 mm because the model's own error adds to it one to one (the last mm
  /// costs ~0.2 s at the approach gain; the stationary trigger often closes first, at ~0.9 mm).
  double arrive_tolerance_m = 0.0005;
  double transport_speed_m_s = 0.25;  ///< Carrying, away from the human.
  /// The safety verdict's speed scale, as the pipeline passes it on, rises at most this fast
  /// (per second; a drop applies at once). The tool's inertia on the wrist sensor is m·a: a
  /// scale stepping 0.25 → 1 under the 0.10 m/s approach read 5.1–6.9 N (1 kg tool), over 003
  /// §IV-C's 5 N close trigger. Ours: 2/s ramps the full range in 0.5 s; at the fastest speed
  /// it scales (transport, 0.25 m/s) that is 0.5 m/s², 0.5 N, under the 1 N contact thresholds
  /// of the guarded descents. Measured, population 2026 (truth): see the commit.
  double speed_scale_rise_per_s = 2.0;
  /// Moving off a contact (ours): the object up off the table or out of the giver's hand
  /// (lift), up from the place (clear), back from the palm (back-off).
  double leave_speed_m_s = 0.15;
  /// The safe end's back-away from the human after a failure or a trip (ours).
  double back_away_speed_m_s = 0.08;
  /// To-human: before the table pick, touch the object's top with the gripper body and take
  /// the grip's height from there (over-object, touch-object): the arm model's error changes
  /// by up to 8 mm vertically between the table view and the pick. Off for objects that must
  /// not be touched there; the height seen from the table view is then used as it is.
  bool touch_object_top = true;
  /// To-human: the pull the human must apply before the robot lets go (000 §3E "desired force").
  double release_pull_n = 5.0;
  /// Also let go on a tap (002's shear-force derivative rule). Off by default: the palm taking
  /// the object's weight looks like a tap, and a receiver who never closes would drop it.
  bool release_on_tap = false;
  /// From-human: the gentle pull toward the robot that tells whether the human still holds.
  WaitReleaseSettings wait_release;
  WaitTakeSettings wait_take;  ///< To-human: waiting for the human to take the object.

  // The guarded descents (control::GuardedDescentSettings): toward a pose goal at a capped
  // speed until the wrist feels contact, or until the goal is reached without any.

  /// To-human, touch-object: the gripper body's underside down onto the table object's top.
  /// Ours, measured: the arm's velocity loop presses on as stiffly as the box is rigid — struck
  /// at 2 cm/s the juice box pushed back 29 N within one 4 ms step (SF_force's 25 N); at 3 mm/s,
  /// up on the first step over 1 N, 11.3 N at the peak (4 mm/s with the contact confirmed over
  /// two steps: 21.5 N). So: 2 cm/s down to 1.5 cm above the top as seen, 3 mm/s from there on,
  /// and one step 1 N over the free reading is the contact (the force's noise is 0.02 N, nothing
  /// accelerates there). Within 4 mm of the goal (as far below the top seen as it started
  /// above) with nothing met, the height seen is kept.
  control::GuardedDescentSettings touch_object{
      .speed_m_s = 0.02,
      .slow_zone_m = 0.015,
      .slow_speed_m_s = 0.003,
      .contact = {control::ForceAxis::WorldUp, 1.0},
      .hold_s = 0.0,
      .hold_comparison = control::HoldComparison::AtLeast,
      .tolerance_m = 0.004,
  };
  /// The touch starts with the body's underside this far above the top seen from the table
  /// view (ours, measured: the arm model's drift between that view and the pick reached
  /// 8.4 mm; vision's top is ~1 cm off).
  double touch_object_clearance_m = 0.03;
  /// Touching the top, the tcp this far past the near face (ours, for our gripper: the body,
  /// 2.5–8.5 cm behind the tcp, then lies over the object's first 4.5 cm and the wrist sensor
  /// behind it, which reaches 1 cm lower, 1.5 cm clear in front of the near face; a sensor that
  /// struck the top's edge anyway would read it 1 cm high).
  double touch_object_past_near_face_m = 0.07;
  /// Then up by this, at this speed, to within this, clear of the top before to-object moves
  /// back (ours).
  double touch_object_rise_m = 0.015;
  double touch_object_rise_speed_m_s = 0.05;
  double touch_object_rise_tolerance_m = 0.005;
  /// A touch this far from the top seen is not the top (another object, the table); ours: the
  /// arm model's drift between the table view and the pick measured up to 8.4 mm, vision's top
  /// ~1 cm.
  double touch_object_gate_m = 0.02;
  /// To-human, approach-object: 000 §3B's search for "the first physical contact with the
  /// object", here along the tool axis (the approach): a face pushing back into the gripper by
  /// more than 3 N for longer than 20 ms ends it (ours, as ContactSearchSettings: above the noise
  /// and the inertial reading of a slow move, below what tips a light object over; the hold so a
  /// single spike does not count). No baseline: nothing is held. 5 cm/s (ours). With nothing
  /// met, the approach's arrive tolerance ends it (copied from arrive_tolerance_m when the
  /// settings are made: change both).
  control::GuardedDescentSettings approach_object{
      .speed_m_s = 0.05,
      .subtract_baseline = false,
      .contact = {control::ForceAxis::IntoTool, 3.0},
      .hold_s = 0.02,
      .hold_comparison = control::HoldComparison::Longer,
      .tolerance_m = arrive_tolerance_m,
  };
  /// To-human, onto-palm: the object lowered onto the open palm until the palm bears it — the
  /// upward force 1 N over its reading in the air (the object's weight leaving the gripper;
  /// ours) — or the human already pulls along the home tool axis with release_pull_n (000 §3E's
  /// "desired force", 003 §IV-C's 5 N; the pull that lets go in wait-take), either for longer
  /// than 20 ms (ours; the pull's threshold is copied from release_pull_n when the settings are
  /// made: change both). 3 cm/s (ours); with nothing met, within 4 mm of the lowest point.
  control::GuardedDescentSettings onto_palm{
      .speed_m_s = 0.03,
      .contact = {control::ForceAxis::WorldUp, 1.0},
      .or_contact = control::ContactCriterion{control::ForceAxis::Given, release_pull_n},
      .hold_s = 0.02,
      .hold_comparison = control::HoldComparison::Longer,
      .tolerance_m = 0.004,
  };
  /// Down by at most this from the over-palm pose. Ours, measured: that pose leaves 1 cm under
  /// the object, and the palm's height is known only as well as vision measured it (the skin
  /// palm point seen from level: ~4 cm high in natural-receiver).
  double onto_palm_depth_m = 0.10;
  /// From-human, put-down: 000 Fig. 3's "put the object on the target place", down until the
  /// surface takes the load, ended on the first cycle with the vertical force 1 N over its
  /// reading in the air (the object's weight leaving the gripper; ours, as touch_object: the
  /// force's noise is ~0.05 N with an object held). The grip is rigid and so is the place:
  /// struck at 2 cm/s the surface pushed back 24–36 N within one 4 ms cycle and 50–72 N before
  /// the arm had stopped (population 2026: ten draws over SF_force's limits), as the juice box
  /// did to touch_object's descent. So 2 cm/s until the tcp is slow_zone_m above where the held
  /// object's lowest edge meets the surface (PutDownPhase: from the held box's size, the grip
  /// and its tilt in the pads), and slow_speed_m_s from there: the contact's peak is the
  /// surface's stiffness times the speed times the few cycles the arm takes to stop (at 3 mm/s
  /// touch_object's peak on the juice box was 11.3 N). Ours, measured on the population (see
  /// the commit): 5 mm/s and 1.5 cm. With nothing met, within 4 mm of the lowest point.
  control::GuardedDescentSettings put_down{
      .speed_m_s = 0.02,
      .slow_zone_m = 0.015,
      .slow_speed_m_s = 0.005,
      .contact = {control::ForceAxis::WorldUp, 1.0},
      .hold_s = 0.0,
      .hold_comparison = control::HoldComparison::AtLeast,
      .tolerance_m = 0.004,
  };
  /// Put-down reads the held object's tilt from the wrist's moment only when the wrist bears at
  /// least this much of its weight (ours: 20 times the force's noise; lighter objects hang as
  /// held, their lowest edge where the grip puts it).
  double put_down_min_weight_n = 1.0;
  /// …and takes the box as upright while its centre of mass lies within this of where the
  /// upright box has it (ours: the moment's error, the tool's gravity model and the grasp's
  /// few millimetres; the cracker box tilted 10° moves it 1.4 cm, 20° 3.1 cm).
  double put_down_tilt_noise_m = 0.01;
  /// The lowest point: the object's bottom this far below the place's surface (ours).
  double put_down_below_place_m = 0.03;
};

}  // namespace handover::task
