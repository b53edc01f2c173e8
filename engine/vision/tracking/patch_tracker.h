#pragma once
// Keeps seeing the grasp centre where the depth sensor cannot (a Kinect reads nothing nearer
// than 0.4 m): the colour patch around it is cut from the last frame with a 3D reading and
// found again in later frames, near where the engine expects it and at the size its distance
// predicts (an image grows as 1 / depth). The match gives the line of sight, no depth: the scale
// the patch matches best at is 3–6 % off on a uniform face (test_colour_sighting), ~1.5 cm at
// 0.3 m, so it only helps the match. 001 localises by colour in the image likewise (Eq. 1–3).
//
// Colour, not grey: a held object's face and the shirt behind it can have the same brightness
// (the purple box on a blue shirt differs by ~8 grey levels). Matching is masked normalised
// cross-correlation (cv::TM_CCOEFF_NORMED) over three scales about the predicted one, refined
// to sub-pixel by a parabola through the neighbouring scores. It runs at the patch's own
// resolution — the grown patch, upsampled, has no more detail than the patch — with the search
// region shrunk to it: 4–10 ms a frame where full resolution took 32–51 ms
// (bench_vision_tracking).

#include <array>
#include <opencv2/core.hpp>
#include <optional>

#include "engine/robot/camera_intrinsics.h"
#include "engine/robot/spatial.h"

namespace handover::vision {

struct PatchTrackerParams {
  /// Half the patch's side at the anchor frame: at 0.42 m, 40 px is 3.2 cm, most of a held
  /// object's face with its edges (a uniform face alone has nothing to match; 28 px left the
  /// purple box's face without contrast).
  int half_px = 40;
  /// Found within this many pixels of the predicted position (full resolution), or not at all:
  /// the engine's prediction already follows the lines of sight, and the arm model's drift
  /// between two frames is well under a millimetre.
  int search_px = 12;
  /// Scales tried, relative to the predicted one.
  std::array<double, 3> scale_steps{0.95, 1.0, 1.05};
  /// Below this normalised correlation the patch is not found (matched at the patch's own
  /// resolution the true place scores 0.70–0.97 on the simulator's approach views).
  double min_score = 0.7;
  /// A patch with less contrast than this (grey-level standard deviation, per channel at most)
  /// cannot be located.
  double min_contrast = 6.0;
  /// Beyond this growth the upsampled patch is too blurred to trust.
  double max_scale = 3.0;
  /// Only the patch's pixels this near the point's depth at the anchor frame are matched: what
  /// lies behind (the shirt 0.2 m back) does not grow as the point does and would pull the
  /// scale toward 1.
  double depth_band_m = 0.04;
  /// ...and they must be at least this share of the patch.
  double min_mask_share = 0.25;
  /// Near the image border only the part of the grown patch inside it is matched, if it is at
  /// least this share of the patch.
  double min_visible_share = 0.3;
};

struct PatchSighting {
  Eigen::Vector3d bearing_camera = Eigen::Vector3d::UnitZ();  ///< Unit, camera frame.
  double score = 0.0;
};

class PatchTracker {
 public:
  explicit PatchTracker(const PatchTrackerParams& params = {}) : params_(params) {}

  /// A frame with a 3D reading of the point: keeps the patch about its projection. False (the
  /// previous patch kept) when the patch does not fit in the image or has no contrast.
  /// `depth_m` (CV_32FC1, registered) tells the point's surface from what lies behind it.
  bool anchor(const cv::Mat& bgr, const cv::Mat& depth_m, const CameraIntrinsics& K,
              const Eigen::Vector3d& p_camera);
  /// Finds the patch in a later frame near `p_camera_predicted`; empty when not found.
  std::optional<PatchSighting> track(const cv::Mat& bgr, const CameraIntrinsics& K,
                                     const Eigen::Vector3d& p_camera_predicted);
  void reset() { anchored_ = false; }
  bool anchored() const { return anchored_; }

 private:
  PatchTrackerParams params_;
  bool anchored_ = false;
  cv::Mat patch_;               ///< CV_8UC3, cut at the anchor frame.
  cv::Mat patch_mask_;          ///< CV_8UC1: the pixels on the point's surface.
  cv::Point2d point_in_patch_;  ///< Where the point lies in it, px.
  double z_anchor_m_ = 0.0;
  // Buffers reused frame to frame.
  cv::Mat region_;  ///< The search region at the patch's resolution.
  cv::Mat scaled_;
  cv::Mat scaled_mask_;
  cv::Mat scores_;
};

}  // namespace handover::vision
