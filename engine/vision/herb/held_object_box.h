#pragma once
// 003 §III-B.2, Fig. 5: the box around the held object, and its features.
//  1) depth image in the camera frame;
//  2) transformed into the hand frame h and cropped to an axis-aligned box;
//  3) decimated and split into clusters of contiguous points, stray outliers removed;
//  4) the cluster closest to the hand origin is the hand cluster;
//  5) the robot hand (forward kinematics) inside that cluster → bypass object detection, the
//     final phase of the handoff may start (5a); otherwise the human hand is cropped, the
//     object being held farthest from the hand (here: the arm behind the wrist is cut away),
//     and a smaller box is fit tightly around the rest (5b). An empty hand's box holds the hand.
// Features (003): 16-bin histograms of R, G and B over the final box's pixels (48) and the
// box's height (1).

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <vector>

#include "engine/robot/rgbd_frame.h"
#include "engine/vision/disjoint_sets.h"
#include "engine/vision/frame_check.h"
#include "engine/vision/herb/box_cloud.h"
#include "engine/vision/vision_packet.h"

namespace handover::vision::herb {

inline constexpr int kHistogramBins = 16;                        // 003: 16 bins per channel
inline constexpr int kColourFeatures = 3 * kHistogramBins;       // 48
inline constexpr int kHeldObjectFeatures = kColourFeatures + 1;  // + height (003 Table I)

struct HeldObjectBoxParams {
  /// Step 2's crop in the hand frame (X across, Y up, Z along shoulder→hand): room for a tall
  /// object held by its lower part, and a little of the forearm behind the hand.
  Eigen::Vector3d crop_min_h{-0.16, -0.14, -0.16};
  Eigen::Vector3d crop_max_h{0.16, 0.30, 0.16};
  int step_px = 2;  ///< Step 3's decimation.
  /// Neighbouring grid points are contiguous when their depths differ by less than this plus
  /// the Kinect's depth noise growth (σ = 1.425e-3·z², DESIGN.md) times `link_sigmas`.
  double link_m = 0.03;
  double link_sigmas = 4.0;
  int min_cluster_points = 15;  ///< Smaller clusters are stray outliers (step 3).
  /// Step 5: the robot hand is in the hand cluster when this many of its points lie within
  /// `robot_radius_m` of it.
  double robot_radius_m = 0.04;
  int robot_min_points = 10;
  /// Step 5b: without a wrist joint, points more than this behind the hand origin (along −Z,
  /// toward the shoulder) are the forearm; with one, those behind the wrist less
  /// `wrist_margin_m` (the skeleton's wrist is noisy; keep the heel of the hand).
  double wrist_cut_m = 0.10;
  double wrist_margin_m = 0.02;
  double tight_quantile = 0.02;  ///< The tight box spans these quantiles (robust to noise).
  int min_box_points = 20;
};

struct HeldObjectFeatures {
  std::array<float, kHeldObjectFeatures> values{};  ///< R(16) G(16) B(16) height_m.
  float height_m() const { return values[kColourFeatures]; }
};

struct HeldObjectBox : DetectionBase {
  bool robot_in_hand_cluster = false;  ///< 5a: skip object detection, final handoff phase.
  int clusters = 0;                    ///< After removing stray outliers.
  int hand_cluster_points = 0;
  int box_points = 0;
  Eigen::Vector3d min_h = Eigen::Vector3d::Zero();  ///< The tight box, hand frame (5b).
  Eigen::Vector3d max_h = Eigen::Vector3d::Zero();
  double height_m = 0.0;  ///< Its extent along the hand frame's Y (up).
  cv::Rect roi_px;        ///< Image rectangle of the tight box's points.
  HeldObjectFeatures features;
  bool has_features = false;
};

class HeldObjectBoxExtractor {
 public:
  explicit HeldObjectBoxExtractor(const HeldObjectBoxParams& params = {}) : params_(params) {}

  /// `T_world_hand`: the hand frame (handFrame()). `p_world_wrist`: the skeleton's wrist, if
  /// known: the forearm is cut behind it (else `wrist_cut_m` behind the origin).
  /// `p_world_robot_hand`: from forward kinematics, if known. Status HandOnly with the tight
  /// box's centre as the packet's point (whether it holds anything is the classifier's call),
  /// also when the robot hand is in the cluster (5a, no features); Lost when no hand cluster.
  HeldObjectBox extract(const RgbdFrame& frame, const Eigen::Isometry3d& T_world_hand,
                        const std::optional<Eigen::Vector3d>& p_world_wrist = std::nullopt,
                        const std::optional<Eigen::Vector3d>& p_world_robot_hand = std::nullopt);

  const HeldObjectBoxParams& params() const { return params_; }

 private:
  HeldObjectBoxParams params_;
  cv::Mat1f depth_;
  std::vector<BoxPoint> points_;
  cv::Mat1i grid_;     // decimated pixel → point index, −1 where none
  DisjointSets sets_;  // clusters of points
  std::vector<int> cluster_size_;
  std::vector<int> kept_;                    // point indices of the final box
  std::array<std::vector<double>, 3> axis_;  // for the quantiles
  FrameClock clock_;
};

}  // namespace handover::vision::herb
