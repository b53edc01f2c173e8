#pragma once
// The pointing scene for the tests and the bench: the `pointing` scenario with its point block
// edited (inclination, distance, object), the human pointing at the task object on the table,
// and a camera looking horizontally across the pointing line, so that finger and object are
// equidistant from it (002 §3.3: φ = 0).

#include <QJsonObject>
#include <QTemporaryDir>
#include <memory>
#include <optional>

#include "tests/vision/common/vision_scene.h"

namespace handover::test {

struct PointingSetup {
  double inclination_deg = 180.0;  ///< 002's θ.
  double distance_m = 0.10;        ///< Fingertip → object centre.
  double aim_sd_deg = 2.0;
  std::uint64_t seed = 21;
  double settle_s = 2.5;
  /// A distractor (catalogue id) standing on the table this far beyond the target along the
  /// pointing line's horizontal direction, at the same distance from the camera.
  std::optional<int> distractor_id;
  double distractor_beyond_m = 0.15;
};

class PointingScene {
 public:
  explicit PointingScene(const PointingSetup& setup);

  VisionScene& scene() { return *scene_; }
  /// Camera 0.55 m from the pointing plane, level, looking at the middle of hand and object.
  const Eigen::Isometry3d& T_world_camera() const { return T_world_camera_; }
  Eigen::Vector3d targetCentre() const { return scene_->taskObjectCentre(); }
  /// Where the true object centre / index tip project in the camera image.
  Eigen::Vector2d targetPx() const;
  Eigen::Vector2d indexTipPx() const;
  Eigen::Vector2d px(const Eigen::Vector3d& p_world) const;
  const sim::SimObject* distractor() const { return distractor_; }

 private:
  QTemporaryDir dir_;
  std::unique_ptr<VisionScene> scene_;
  Eigen::Isometry3d T_world_camera_ = Eigen::Isometry3d::Identity();
  const sim::SimObject* distractor_ = nullptr;
};

}  // namespace handover::test
