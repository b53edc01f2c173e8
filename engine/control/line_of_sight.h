#pragma once
// The grasp point below the depth sensor's range. A Kinect gives no depth nearer than 0.4 m,
// so the last ~0.3 m of an approach used to be blind: the grasp point froze at the last 3D
// sighting and the change of the arm model's error over that travel landed on the grasp
// (~1 cm, docs/engine.md). The colour image still shows the target there, and a patch tracker
// (vision::PatchTracker) gives the line of sight to the grasp centre — no depth.
//
// Lines and the estimate are in the engine's world, through the same arm model as the tcp, so
// the model's error common to camera and tcp cancels (004 §V) and what is followed is the
// change of that error since the last depth reading. Each line moves the estimate part of the
// way to the line's point nearest it: across the line it is corrected, along it kept. The
// camera sits 8 cm beside the tool axis, so the lines turn about the target as the tool comes
// in (11° at 0.4 m, 28° at 0.15 m) and a depth error is partly corrected too.

#include <Eigen/Core>

namespace handover::control {

struct LineOfSightSettings {
  /// Each line moves the estimate this share of the way onto it: ~10 lines (0.3 s at 30 Hz)
  /// average a patch tracker's noise (1–2 mm across the line at 0.25 m) while a drift of a few
  /// mm over the approach is followed.
  double gain = 0.3;
  /// A line passing farther than this from the current estimate is not the target (a tracker
  /// that slid onto a finger or the hand's edge).
  double gate_m = 0.015;
  /// Nor one that would take the estimate farther than this from the last 3D sighting: the
  /// arm model's drift over the blind 0.3 m is ~1 cm (docs/engine.md).
  double max_shift_m = 0.02;
};

class LineOfSightFilter {
 public:
  explicit LineOfSightFilter(const LineOfSightSettings& settings = {}) : settings_(settings) {}

  /// Starts over from a 3D sighting.
  void reset(const Eigen::Vector3d& p_world_anchor);
  /// One colour-only sighting: the line through `p_world_camera` along `direction_world` (need
  /// not be unit). False, and the estimate unchanged, when the gates reject it or it is
  /// degenerate.
  bool add(const Eigen::Vector3d& p_world_camera, const Eigen::Vector3d& direction_world);

  const Eigen::Vector3d& estimate() const { return p_world_; }
  const Eigen::Vector3d& anchor() const { return p_world_anchor_; }
  int accepted() const { return accepted_; }
  int rejected() const { return rejected_; }

 private:
  LineOfSightSettings settings_;
  Eigen::Vector3d p_world_anchor_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_ = Eigen::Vector3d::Zero();
  int accepted_ = 0;
  int rejected_ = 0;
};

}  // namespace handover::control
