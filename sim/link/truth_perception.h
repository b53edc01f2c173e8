#pragma once
// `truth` perception: what the vision pipeline would report, taken from the simulator's ground
// truth plus a noise model — for fast sweeps where vision is not the point (HandoverSim's
// state mode). It keeps vision's limits that matter to control: the target must be inside the
// camera's field of view, in front of it beyond the Kinect's minimum range (nearer, a held
// object gives a colour-only line of sight, as vision's patch tracker does), and not behind the
// body; each reading carries noise of the size vision measures (docs/vision.md). It measures in
// the camera the simulator really had at exposure, and reports through the pose the engine
// gave the frame (its own arm model's): as with real images, the engine's kinematic error
// lands on what it sees.

#include <random>

#include "engine/perception/perception.h"
#include "sim/link/sim_robot_link.h"
#include "sim/world/sim_world.h"

namespace handover::sim {

struct TruthNoise {
  double point_sd_m = 0.004;  ///< Per axis; the wrist model's median error is ~5 mm.
  double body_sd_m = 0.01;
  double min_range_m = 0.40;  ///< Kinect v1: no depth closer than this.
  /// Nearer than min_range_m the colour image still shows a held object: a bearing without
  /// depth, down to 0.15 m, as far as vision::PatchTracker follows it (test_colour_sighting;
  /// the camera's 8 cm beside the tool axis takes the grasp centre out of view at ~0.17 m).
  /// Not in a dark scene: there the tracker finds nothing to match (0 of 25 views even with
  /// its contrast threshold lowered to 1.5 grey levels).
  double colour_min_range_m = 0.15;
  /// Per axis, of a bearing: vision::PatchTracker's 0.4–2.5 mm across the line at 0.15–0.4 m
  /// (test_colour_sighting), ~1.5 mm at 0.25 m.
  double bearing_sd_rad = 0.006;
  double hand_hidden_behind_m = 0.08;  ///< As the body tracker: hand behind the torso.
};

/// Where a centred grip on the (upright, box-like) object goes when the gripper comes along the
/// horizontal `approach`: on its near face, in the pads' band just below its top.
Eigen::Vector3d trueGraspCentre(const SimObject& object, const Eigen::Vector3d& approach);

class TruthPerception final : public perception::Perception {
 public:
  /// `link` delivers the frames perceive() is handed (it knows their true camera poses).
  TruthPerception(const SimWorld& world, const SimRobotLink& link, std::uint64_t seed,
                  const TruthNoise& noise = {});

  const perception::Percept& perceive(const perception::Request& request,
                                      const CameraFrame& frame) override;
  void reset() override;

 private:
  enum class Sight { None, ColourOnly, Depth };
  Sight sight(const CameraIntrinsics& K, const Eigen::Vector3d& p_world) const;
  bool visible(const CameraIntrinsics& K, const Eigen::Vector3d& p_world) const {
    return sight(K, p_world) == Sight::Depth;
  }
  /// A true world point seen in colour only, as a patch tracker measures it: the line of sight,
  /// with noise, into the percept.
  void colourSighting(const Eigen::Vector3d& p_world);
  /// A true world point as the camera measures it, with noise, in the camera frame.
  Eigen::Vector3d measure(const Eigen::Vector3d& p_world, double sd);
  bool handHidden() const;
  void perceiveObject(const SimObject& object, const CameraFrame& frame, bool on_surface);
  void perceiveHand(const CameraFrame& frame);
  void perceiveBody(const CameraFrame& frame);
  Eigen::Vector3d noise(double sd);

  const SimWorld& world_;
  const SimRobotLink& link_;
  TruthNoise noise_;
  Eigen::Isometry3d T_world_camera_true_ = Eigen::Isometry3d::Identity();  ///< This frame's.
  std::uint64_t seed_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  perception::Percept out_;
  std::optional<double> last_stamp_s_;
};

}  // namespace handover::sim
