#pragma once
// 003 §III-A, correcting the tracked hand.
// (1) The tracker lags fast motion, so the hand is moved to the closest 3D point in a small box
// around the estimate (Fig. 3a): the hand held out is the person's part nearest the robot, and
// a good estimate is hardly moved. That point is the front of what the hand presents (finger
// tips of an open hand, a held object's face), not the palm's centre: 8–13 cm from it in the
// simulator. It is what the robot reaches toward.
// (2) When the robot's hand is near, the two merge in the point cloud (Fig. 3b): the estimate
// is discarded when the robot hand is closer than 15 cm to the human hand and embedded in the
// human cloud. The cloud here is not segmented by person, so "embedded" means: depth points
// (the human's, or the robot's own merged with them) lie around the robot hand's position.
// Works on any RGB-D frame with its T_world_camera (eye-in-hand or overview).

#include <Eigen/Geometry>
#include <optional>
#include <utility>
#include <vector>

#include "engine/robot/rgbd_frame.h"
#include "engine/vision/frame_check.h"
#include "engine/vision/herb/box_cloud.h"
#include "engine/vision/vision_packet.h"

namespace handover::vision::herb {

struct HandCorrectionParams {
  /// Half size of the world-axis box around the estimate. 003 says "small"; 12 cm covers the
  /// tracker's lag at a brisk 0.5 m/s (τ·v = 7.5 cm) plus its noise.
  double box_half_m = 0.12;
  int step_px = 2;  ///< Decimation of the depth image inside the box.
  /// The nearest point is the k-th nearest, so that a few stray depth pixels cannot win.
  int nearest_rank = 5;
  int min_points = 20;  ///< Fewer points in the box: nothing there to correct to.
  /// 003: estimates are discarded when the robot hand is closer than this to the human hand…
  double merge_distance_m = 0.15;
  /// …and embedded in the human cloud: at least `embed_min_points` points within this of it.
  double embed_radius_m = 0.04;
  int embed_min_points = 15;
};

struct HandCorrection : DetectionBase {
  Eigen::Vector3d p_world_hand = Eigen::Vector3d::Zero();  ///< Corrected (or the estimate).
  Eigen::Vector3d p_world_estimate = Eigen::Vector3d::Zero();
  double shift_m = 0.0;  ///< How far the correction moved the estimate.
  int box_points = 0;
  /// Robot hand within merge_distance_m and inside the human cloud: the estimate is discarded
  /// (packet.status == Lost), the caller keeps its previous one (003 §III-A).
  bool merged_with_robot = false;
};

class HandPositionCorrector {
 public:
  explicit HandPositionCorrector(const HandCorrectionParams& params = {}) : params_(params) {}

  /// `p_world_hand_estimate`: the tracker's hand. `p_world_robot_hand`: the robot hand from
  /// forward kinematics, if known (enables the merge filter). The closest point is taken with
  /// respect to `p_world_reference` (the robot), or the camera when not given.
  HandCorrection correct(const RgbdFrame& frame, const Eigen::Vector3d& p_world_hand_estimate,
                         const std::optional<Eigen::Vector3d>& p_world_robot_hand = std::nullopt,
                         const std::optional<Eigen::Vector3d>& p_world_reference = std::nullopt);

  const HandCorrectionParams& params() const { return params_; }

 private:
  HandCorrectionParams params_;
  cv::Mat1f depth_;
  std::vector<BoxPoint> points_;
  std::vector<std::pair<float, int>> distances_;  // to the reference, point index
  FrameClock clock_;
};

}  // namespace handover::vision::herb
