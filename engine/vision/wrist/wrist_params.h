#pragma once
// Settings of the wrist-model detector (000 §3A, Eq. 3, Fig. 5), depth only. Defaults are the
// paper's where it gives a number, else the body measures they follow from (cited per field).

#include "engine/vision/grasp_area.h"
#include "engine/vision/wrist/depth_components.h"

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

  // --- Cross-sections across the forearm (000 Eq. 3).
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
  double min_forearm_run_m = 0.03;
  int max_glitch_sections = 2;

  // --- Beyond the wrist: hand and object (000 Fig. 4b).
  /// Wrist to finger tips of a hand (palm ~10 cm + fingers ~8 cm, curled less).
  double hand_length_m = 0.20;
  double hand_half_width_m = 0.06;  ///< Half the hand's breadth plus the thumb.
  /// Fingers lying on an object stand in front of its surface by at least their thickness
  /// (~1.5 cm); this much nearer than the object's fitted surface is hand.
  double finger_relief_m = 0.008;
  double min_object_m2 = 0.0008;  ///< Less than 8 cm² beyond the hand is no object.

  GripperGeometry gripper;  ///< For graspability and the tracking point (000 Eq. 4–5).
};

}  // namespace handover::vision
