#pragma once
// `truth` perception: what the vision pipeline would report, taken from the simulator's ground
// truth plus a noise model — for fast sweeps where vision is not the point (HandoverSim's
// state mode). It keeps vision's limits that matter to control: the target must be inside the
// camera's field of view, in front of it beyond the Kinect's minimum range, and not behind the
// body; each reading carries noise of the size vision measures (docs/vision.md).

#include <random>

#include "engine/perception/perception.h"
#include "sim/world/sim_world.h"

namespace handover::sim {

struct TruthNoise {
  double point_sd_m = 0.004;  ///< Per axis; the wrist model's median error is ~5 mm.
  double body_sd_m = 0.01;
  double min_range_m = 0.40;           ///< Kinect v1: no depth closer than this.
  double hand_hidden_behind_m = 0.08;  ///< As the body tracker: hand behind the torso.
};

/// Where a centred grip on the (upright, box-like) object goes when the gripper comes along the
/// horizontal `approach`: on its near face, in the pads' band just below its top.
Eigen::Vector3d trueGraspCentre(const SimObject& object, const Eigen::Vector3d& approach);

class TruthPerception final : public perception::Perception {
 public:
  TruthPerception(const SimWorld& world, std::uint64_t seed, const TruthNoise& noise = {});

  const perception::Percept& perceive(const perception::Request& request,
                                      const CameraFrame& frame) override;
  void reset() override;

 private:
  bool visible(const Eigen::Isometry3d& T_world_camera, const CameraIntrinsics& K,
               const Eigen::Vector3d& p_world) const;
  bool handHidden() const;
  void perceiveObject(const SimObject& object, const CameraFrame& frame, bool on_surface);
  void perceiveHand(const CameraFrame& frame);
  void perceiveBody(const CameraFrame& frame);
  Eigen::Vector3d noise(double sd);

  const SimWorld& world_;
  TruthNoise noise_;
  std::uint64_t seed_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  perception::Percept out_;
  std::optional<double> last_stamp_s_;
};

}  // namespace handover::sim
