#pragma once
// Test fixture for the vision suites: a simulated world whose human holds out a hand (with or
// without an object), viewed by the eye-in-hand camera from any pose, with ground truth.
// The arm is folded away and not drawn, so that only the camera's pose matters (a real wrist
// camera sees at most its finger tips at the image bottom, never its own arm).

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>

#include "engine/robot/rgbd_frame.h"
#include "sim/render/draw_item.h"
#include "sim/scenario/scenario.h"
#include "sim/world/sim_world.h"

namespace handover::test {

struct VisionSceneOptions {
  std::string scenario = "natural-giver";
  std::string object;  ///< Overrides the scenario's object (catalogue id or name) if set.
  std::optional<Eigen::Vector3f> skin_rgb;
  std::optional<bool> glove;
  std::string lighting;               ///< Overrides: normal, dark, warm, cold.
  std::optional<double> light_level;  ///< Overrides the preset's brightness factor.
  std::optional<std::uint64_t> seed;
  double settle_s = 3.0;  ///< Simulated time before the first view: the hand is out and still.
};

struct SceneView {
  RgbdFrame frame;        ///< What the Kinect model senses (noise, holes, range gate).
  cv::Mat ideal_depth_m;  ///< The same view without the sensor model.
  cv::Mat labels;         ///< CV_8UC1 sim::SceneLabel per pixel.
  cv::Mat1b maskOf(sim::SceneLabel label) const;  ///< 255 where labels == label.
};

class VisionScene {
 public:
  explicit VisionScene(const VisionSceneOptions& options = {});

  sim::SimWorld& world() { return *world_; }
  const sim::Scenario& scenario() const { return scenario_; }
  /// Advances the simulation (the human moves, tremors, the object settles in the hand).
  void step(double seconds) { world_->stepFor(seconds); }

  /// Centre of the task object (if held or on the table) in the world.
  Eigen::Vector3d taskObjectCentre() const;
  /// Centre of the active palm in the world.
  Eigen::Vector3d palmCentre() const;

  /// A camera on the robot's side of `target_world` at `distance_m` along world −x, shifted
  /// by (dy, dz) metres, looking at target + look_offset (so the target need not be centred).
  static Eigen::Isometry3d cameraFacing(
      const Eigen::Vector3d& target_world, double distance_m,
      const Eigen::Vector2d& shift_yz = Eigen::Vector2d::Zero(),
      const Eigen::Vector3d& look_offset = Eigen::Vector3d::Zero());

  /// Renders the sensed frame, the ideal depth and the labels from T_world_camera.
  void view(const Eigen::Isometry3d& T_world_camera, SceneView& out);

 private:
  sim::Scenario scenario_;
  std::unique_ptr<sim::SimWorld> world_;
};

}  // namespace handover::test
