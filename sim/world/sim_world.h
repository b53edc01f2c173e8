#pragma once
// The whole simulated workcell: robot arm with gripper, wrist sensor and eye-in-hand RGB-D
// camera, table, conveyor, objects, and a behaving human; plus a fixed overview camera.
// One call to step() advances it by one fixed physics step, deterministically.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "engine/robot/rgbd_frame.h"
#include "sim/physics/bullet_world.h"
#include "sim/physics/sim_arm.h"
#include "sim/render/kinect_model.h"
#include "sim/render/lighting.h"
#include "sim/scenario/human_behaviour.h"
#include "sim/scenario/object_catalog.h"
#include "sim/scenario/scenario.h"
#include "sim/world/contact_recorder.h"
#include "sim/world/hand_watch.h"
#include "sim/world/human_body.h"
#include "sim/world/sim_object.h"
#include "sim/world/static_scene.h"

namespace handover::sim {

class Renderer;

struct SimWorldOptions {
  std::optional<std::uint64_t> seed;  ///< Overrides the scenario's seed.
  PhysicsSettings physics;
  ArmParams arm;
  HumanBodyParams human;
  int table_objects = 4;
  double camera_rate_hz = 30.0;  ///< Kinect v1 frame rate.  ///< Besides the task object, how many
                                 ///< catalogue objects lie on the table.
  std::filesystem::path catalog_file = resourceDir() / "objects.json";
};

class SimWorld {
 public:
  explicit SimWorld(const Scenario& scenario, const SimWorldOptions& options = {});
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  /// One physics step: the human senses and acts, the arm applies its command, Bullet steps,
  /// sensors and contacts are read.
  void step();
  void stepFor(double seconds);
  double time_s() const { return physics_.time_s(); }
  double dt_s() const { return physics_.settings().dt_s; }
  std::uint64_t seed() const { return seed_; }

  SimArm& arm() { return *arm_; }
  const SimArm& arm() const { return *arm_; }
  const HumanBody& human() const { return *human_; }
  const HumanIntent& humanIntent() const { return behaviour_.current(); }
  const Scenario& scenario() const { return scenario_; }
  const std::vector<std::unique_ptr<SimObject>>& objects() const { return objects_; }
  LightingPreset lighting() const { return lighting_; }  ///< The scenario's, parsed.
  /// The object the scenario's task is about (held by a giver, on the table for to-human).
  const SimObject& taskObject() const { return *task_object_; }
  const ContactRecorder& contacts() const { return contacts_; }

  /// True once per camera period (30 Hz): the step after which a real camera would deliver.
  bool cameraFrameDue() const;
  /// The human's hand is in the eye-in-hand camera's image and depth range (truth; fed to the
  /// human as HumanSenses::robot_camera_faces_hand).
  bool cameraFacesHand() const;
  /// Eye-in-hand RGB-D frame with the Kinect sensor models applied; buffers are reused.
  void renderEyeInHand(RgbdFrame& frame);
  /// The same camera without sensor noise: what tests compare against.
  void renderEyeInHandIdeal(RgbdFrame& frame);
  /// The eye-in-hand camera's ideal image as if it were at T_world_camera (tests, tools).
  void renderFrom(const Eigen::Isometry3d& T_world_camera, RgbdFrame& frame);
  /// The eye-in-hand camera's sensed image (Kinect models applied) as if it were at
  /// T_world_camera: vision tests view the hand from chosen poses without driving the arm.
  void renderSensedFrom(const Eigen::Isometry3d& T_world_camera, RgbdFrame& frame);
  /// Ground-truth labels (CV_8UC1 of SceneLabel) of what each pixel of an ideal frame from
  /// T_world_camera shows, and that frame's ideal depth if asked for (it is rendered anyway).
  /// Costs one depth render per label present (~3 ms each).
  void renderLabels(const CameraIntrinsics& K, const Eigen::Isometry3d& T_world_camera,
                    cv::Mat& labels, cv::Mat* ideal_depth_m = nullptr);
  /// The operator's fixed overview of the scene (no depth noise model).
  void renderOverview(RgbdFrame& frame);
  static Eigen::Isometry3d T_world_overview();

  /// Leaves the robot out of every camera image: vision tests place the eye-in-hand camera
  /// anywhere, and a wrist camera never sees its own arm where the fixture parks it.
  void setRobotVisible(bool visible) { robot_visible_ = visible; }

  /// Everything a camera could see, as draw items (for any renderer).
  void collectDrawItems(std::vector<DrawItem>& items) const;

 private:
  void placeObjects(int table_objects);
  Renderer& renderer();
  void render(const CameraIntrinsics& K, const Eigen::Isometry3d& T_world_camera, RgbdFrame& frame);
  void render(const CameraIntrinsics& K, const Eigen::Isometry3d& T_world_camera, RgbdFrame& frame,
              cv::Mat& depth_out);

  Scenario scenario_;
  std::uint64_t seed_;
  LightingPreset lighting_;
  Lighting light_;  ///< The preset at the scenario's light level.
  std::vector<ObjectSpec> catalog_;
  BulletWorld physics_;
  ContactRecorder contacts_;
  std::unique_ptr<StaticScene> scene_;
  std::unique_ptr<SimArm> arm_;
  std::vector<std::unique_ptr<SimObject>> objects_;
  std::vector<SimObject*> object_ptrs_;
  const SimObject* task_object_ = nullptr;
  std::unique_ptr<HumanBody> human_;
  HumanBehaviour behaviour_;
  std::vector<const btCollisionObject*> finger_colliders_;

  std::unique_ptr<Renderer> renderer_;
  int face_texture_ = -1;
  // Made with the renderer: their noise tables cost ~30 ms, wasted on physics-only runs.
  std::optional<KinectDepthModel> depth_model_;
  std::optional<RgbNoiseModel> rgb_noise_;
  std::uint64_t frame_index_ = 0;
  double camera_period_s_;
  HandWatch hand_watch_;
  long steps_ = 0;
  bool robot_visible_ = true;
  std::vector<DrawItem> draw_items_;
  std::vector<DrawItem> label_items_;
  cv::Mat ideal_depth_;
  cv::Mat label_bgr_, label_depth_, label_full_depth_;
};

}  // namespace handover::sim
