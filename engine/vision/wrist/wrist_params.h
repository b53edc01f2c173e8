#pragma once
// Settings of the wrist-model detector (000 §3A, Eq. 3, Fig. 5), depth only. Defaults are the
// paper's where it gives a number, else the body measures they follow from (cited per field).

#include "engine/vision/grasp_area.h"
#include "engine/vision/wrist/depth_components.h"
#include "engine/vision/wrist/object_surface.h"
#include "engine/vision/wrist/silhouette_rows.h"

namespace handover::vision {

struct WristParams {
  // --- Foreground: the person and what they hold, in front of the background.
  double min_range_m = 0.4;  ///< Kinect v1 gives nothing nearer.
  double max_range_m = 2.5;  ///< A hand held out to the robot is well inside arm's reach.
  /// The nearest surface counts once it covers this much (m² at its depth): a held object or
  /// a hand (~60 cm²), not a speck of noise.
  double near_surface_m2 = 0.0015;
  /// The depth window behind the nearest surface: the held-out forearm recedes from the
  /// hand toward the elbow (forearm 27 cm, 000's subjects alike), the torso behind stays out.
  double depth_window_m = 0.25;
  DepthJump jump;  ///< Where one surface ends and the next begins.
  /// Smallest region worth looking at (m² at its depth).
  double min_region_m2 = 0.003;

  // --- Cross-sections across the forearm (000 Eq. 3), in half-resolution pixels.
  int section_step_px = 1;  ///< Spacing of the cross-sections along the arm's axis.
  int section_gap_px = 3;   ///< Holes in a cross-section shorter than this are bridged.
  int min_section_points = 8;
  /// A forearm is 5–10 cm across (radius 2.5–5 cm); the simulator's is 7.2 cm.
  double forearm_min_width_m = 0.045;
  double forearm_max_width_m = 0.13;
  /// a2 must exceed this to count as positive: 1/(2·15 cm), a profile flatter than a
  /// cylinder of 15 cm radius is no forearm (a forearm's 1/(2r) is 10–20 1/m).
  double min_forearm_a2 = 1.0 / (2.0 * 0.15);
  /// ...and stay below this: 1/(2·2 cm·cos 60°), a forearm of 2 cm radius pointing 60° toward
  /// the camera (oblique cuts steepen the profile by 1/cos). Box corners fit sharper.
  double max_forearm_a2 = 1.0 / (2.0 * 0.02 * 0.5);
  /// A cylinder's cross-section fits a parabola to a few millimetres (the simulator's forearm:
  /// 3–5 mm rms with the silhouette's edges); corners and steps of other things fit worse.
  double max_forearm_rms_m = 0.010;
  /// "Stably positive" (000: a2 is always positive below the wrist): a2's running median
  /// over this many sections — about 1 cm of arm — is positive...
  int a2_median_window = 7;
  /// ...over a run at least this long (m along the arm), bridging single glitches of up to
  /// this many sections. The wrist is the end of the first such run from the elbow side.
  /// 2.5 cm: near the wrist the hand hides the forearm's side and its sections narrow below
  /// forearm_min_width_m, so the visible run can be under 3 cm (a small bottle held at 0.7 m).
  double min_forearm_run_m = 0.025;
  int max_glitch_sections = 2;
  /// The forearm's wrist end may lie this much deeper than its elbow end, no more: the hand
  /// is held out toward the camera, so the forearm recedes toward the elbow (a forearm across
  /// the view, tilted a little away, stays within it).
  double max_forearm_approach_m = 0.02;

  // --- Beyond the wrist: hand and object (000 Fig. 4b).
  /// What lies this much behind the wrist's depth is more forearm or the body: the hand is
  /// held out toward the camera in front of its wrist.
  double beyond_depth_margin_m = 0.03;
  /// ...and what is this much nearer than the wrist is hand or object wherever it lies (the
  /// forearm recedes from the wrist: its sections before the wrist are all deeper).
  double in_front_of_wrist_m = 0.03;
  /// A reading lies on the object's fitted face when within base + per_z2·z² of it: three
  /// times the Kinect's σ = 1.425e-3·z² plus a disparity step (≈ z²/348) and a few mm for a
  /// cylinder's departure from its parabola. Fingers across the object stand 1.6 cm in front
  /// of it (their thickness), the palm beside it further back.
  double surface_tol_base_m = 0.003;
  double surface_tol_per_z2 = 0.004;
  /// The fit itself takes a tighter band (the half-resolution means are less noisy than one
  /// reading), so that finger tips curling back onto the face do not tilt it.
  double fit_tol_fraction = 0.6;
  /// What lies this much behind the object's face is not on it: more than its own relief
  /// (a cylinder of 3.3 cm radius recedes 1 cm within ±2.5 cm of its axis)...
  double behind_surface_m = 0.012;
  /// At full resolution single readings are noisier than the half-resolution means.
  double full_res_tol_factor = 1.5;
  SurfaceFitSettings surface;
  SilhouetteSettings silhouette;  ///< The mask's sides, where Eq. 5's left point is read.
  double min_object_m2 = 0.0008;  ///< Less than 8 cm² beyond the hand is no object.
  /// ...nor is one less than this tall in the image: the catalogue's flattest object (a soap
  /// bar) is 3.5 cm thick, an empty palm held out flat shows 1–2 cm of its edge.
  double min_object_height_m = 0.03;

  GripperGeometry gripper;  ///< For graspability and the tracking point (000 Eq. 4–5).
};

}  // namespace handover::vision
