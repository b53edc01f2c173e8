#include "tests/vision/common/vision_scene.h"

#include <numbers>

namespace handover::test {

cv::Mat1b SceneView::maskOf(sim::SceneLabel label) const {
  cv::Mat1b mask;
  cv::compare(labels, static_cast<int>(label), mask, cv::CMP_EQ);
  return mask;
}

VisionScene::VisionScene(const VisionSceneOptions& options)
    : scenario_(sim::loadScenario(options.scenario)) {
  if (!options.object.empty())
    scenario_.object = options.object;
  if (options.skin_rgb)
    scenario_.human.skin_rgb = *options.skin_rgb;
  if (options.glove)
    scenario_.human.glove = *options.glove;
  if (!options.lighting.empty())
    scenario_.lighting = options.lighting;
  if (options.light_level)
    scenario_.light_level = *options.light_level;
  sim::SimWorldOptions world_options;
  world_options.seed = options.seed;
  world_ = std::make_unique<sim::SimWorld>(scenario_, world_options);
  // Fold the arm away from the person (base turned half a turn): the test places the camera.
  Vector6d q = sim::ArmParams{}.home_q;
  q[0] += std::numbers::pi;
  world_->arm().resetJointPositions(q);
  world_->setRobotVisible(false);
  world_->stepFor(options.settle_s);
}

Eigen::Vector3d VisionScene::taskObjectCentre() const {
  return world_->taskObject().T_world_object().translation();
}

Eigen::Vector3d VisionScene::palmCentre() const {
  return world_->human().T_world_palm().translation();
}

Eigen::Isometry3d VisionScene::cameraFacing(const Eigen::Vector3d& target_world, double distance_m,
                                            const Eigen::Vector2d& shift_yz,
                                            const Eigen::Vector3d& look_offset) {
  const Eigen::Vector3d eye =
      target_world + Eigen::Vector3d(-distance_m, shift_yz.x(), shift_yz.y());
  return opticalLookAt(eye, target_world + look_offset);
}

void VisionScene::view(const Eigen::Isometry3d& T_world_camera, SceneView& out) {
  world_->renderSensedFrom(T_world_camera, out.frame);
  // A fresh buffer each view, as before: callers may keep a shallow copy of the last one.
  out.ideal_depth_m.release();
  world_->renderLabels(out.frame.intrinsics, T_world_camera, out.labels, &out.ideal_depth_m);
}

}  // namespace handover::test
