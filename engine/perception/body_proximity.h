#pragma once
// SF_body's cue (000 §3D: "the safety of the whole human body depending on the depth map"): the
// nearest point of the person to the camera, outside the handover zone. The hand, what it holds
// and its forearm are meant to come near the robot; the rest of the body is not.
//
// From the depth map: every stride-th pixel is back-projected and placed in the world with the
// camera pose of the frame (the robot's kinematics); dropped are
//  - pixels the caller marks as the handover target (the detectors' object, hand and forearm
//    masks), so the held object and the arm are never taken for the body;
//  - points inside the handover zone, a sphere about the target;
//  - the static workcell: points below the table top plus a margin (table, floor, conveyor);
//  - when asked (no target whose arm the masks could exclude), thin parts: points on a
//    surface narrower than min_body_extent_m across the image's rows or columns (an arm, a
//    hand): the body SF_body guards is the torso and the head (as the truth mode's skeleton
//    gives it); a lowered arm near the robot is SF_force's business, not an intruding body.
// The robot's own gripper never shows: the Kinect reads nothing nearer than 0.4 m.
// The k-th nearest remaining point is reported, so that a single noise reading is not the body.

#include <Eigen/Geometry>
#include <limits>
#include <opencv2/core.hpp>
#include <optional>
#include <span>
#include <vector>

#include "engine/robot/camera_intrinsics.h"

namespace handover::perception {

struct BodyProximityParams {
  /// Every stride-th pixel in u and v (at 640×480 and 4: 19 200 points, 1.5 cm apart at 2 m).
  int stride_px = 4;
  /// Kinect v1's range: nothing nearer, little worth trusting farther.
  double min_range_m = 0.4;
  double max_range_m = 3.5;
  /// The workcell's table top: points below it (plus the margin) are the static cell (table,
  /// floor, conveyor). From resources/workcell.json (runner::visionSettings); without a
  /// workcell, none (−∞: every point may be the body).
  double table_top_z_m = -std::numeric_limits<double>::infinity();
  /// Above the table top: its depth noise (σ = 1.425e-3·z², 6 mm at 2 m) and the place markers.
  double above_table_margin_m = 0.03;
  /// The handover zone's radius about the target: the held object (≤ 15 cm tall) and the hand
  /// around it. The rest of the arm is excluded by the target mask, not by a larger sphere: the
  /// torso stands about 27 cm behind a held-out object (measured in natural-giver).
  double zone_radius_m = 0.15;
  /// More of the static workcell, world frame: what stands on the table (objects up to 27 cm
  /// tall, the cereal box) is not the body (workcell.json's static_boxes, through
  /// runner::visionSettings). A person leaning over the table there is not seen by this check.
  std::vector<Eigen::AlignedBox3d> workcell_boxes;
  /// The k-th nearest point is the answer (k = 3: one or two noise readings are ignored).
  int kth_nearest = 3;
  /// A point counts only where its surface spans at least this across its image row and its
  /// image column (a depth-continuous run). The simulated person (sim/scenario/
  /// human_geometry.h): forearm ≤ 0.10 m thick, hand ~0.09 m wide, head ≥ 0.15 m, torso ~0.35
  /// m. A run cut by the image border is not judged thin (the rest may lie outside).
  double min_body_extent_m = 0.13;
  /// Neighbouring pixels belong to one surface when their depths differ by less than this...
  double surface_jump_m = 0.03;
  /// ...and across holes (no reading) of up to this many pixels.
  int max_hole_px = 6;
};

/// A cylinder (flat ends) excluded like the zone: the held-out forearm, from the wrist to near
/// the elbow, which the target's masks may cover only in part.
struct ExcludedCylinder {
  Eigen::Vector3d p_world_begin = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_end = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
  bool contains(const Eigen::Vector3d& p_world) const;
};

struct BodyProximity {
  bool found = false;
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();   ///< The nearest body point.
  Eigen::Vector3d p_camera = Eigen::Vector3d::Zero();  ///< The same in the camera frame.
  double distance_m = 0.0;                             ///< From the camera's centre.
  int candidates = 0;  ///< Sampled points left after the exclusions.
  int thin = 0;        ///< Sampled points dropped as lying on a thin part (arm, hand).
};

class BodyProximityFinder {
 public:
  explicit BodyProximityFinder(const BodyProximityParams& params = {}) : params_(params) {}

  /// `depth_m`: sanitized depth (0 = no reading). `exclude`: empty, or CV_8UC1 of the depth's
  /// size, nonzero on the handover target (object, hand, forearm). `p_world_zone_centres`:
  /// the handover zone's centres (the target seen, the hand where it was expected), none when
  /// there is no target. `cylinders`: more of the target (the forearm). `drop_thin_parts`:
  /// also drop points on thin parts (min_body_extent_m).
  const BodyProximity& find(const cv::Mat1f& depth_m, const CameraIntrinsics& K,
                            const Eigen::Isometry3d& T_world_camera,
                            std::span<const Eigen::Vector3d> p_world_zone_centres,
                            const cv::Mat1b& exclude = {},
                            std::span<const ExcludedCylinder> cylinders = {},
                            bool drop_thin_parts = false);
  /// One zone centre, or none.
  const BodyProximity& find(const cv::Mat1f& depth_m, const CameraIntrinsics& K,
                            const Eigen::Isometry3d& T_world_camera,
                            const std::optional<Eigen::Vector3d>& p_world_zone_centre,
                            const cv::Mat1b& exclude = {},
                            std::span<const ExcludedCylinder> cylinders = {});
  const BodyProximity& last() const { return out_; }
  const BodyProximityParams& params() const { return params_; }

 private:
  struct Sample {
    float distance_m;
    float x, y, z;  // camera frame
  };
  /// Metric extent of the depth-continuous run through every sampled pixel, along its row
  /// (`along_rows` true) or its column; +inf when the run reaches the image border.
  void measureRuns(const cv::Mat1f& depth_m, double f_px, bool along_rows, cv::Mat1f& extent);

  BodyProximityParams params_;
  BodyProximity out_;
  std::vector<Sample> samples_;
  cv::Mat1f row_extent_, col_extent_;  // per sampled pixel (grid of stride)
};

}  // namespace handover::perception
