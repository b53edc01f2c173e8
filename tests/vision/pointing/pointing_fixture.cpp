#include "tests/vision/pointing/pointing_fixture.h"

#include <QFile>
#include <QJsonDocument>
#include <stdexcept>

#include "engine/resources.h"
#include "sim/scenario/human_geometry.h"
#include "sim/world/scene_layout.h"

namespace handover::test {

PointingScene::PointingScene(const PointingSetup& s) {
  // The scenario file with the point block edited, written where VisionScene reads it by path.
  QFile in(QString::fromStdString((resourceDir() / "scenarios" / "pointing.json").string()));
  if (!in.open(QIODevice::ReadOnly))
    throw std::runtime_error("cannot read resources/scenarios/pointing.json");
  QJsonObject root = QJsonDocument::fromJson(in.readAll()).object();
  QJsonObject behaviour = root["behaviour"].toObject();
  QJsonObject point = behaviour["point"].toObject();
  point["inclination_deg"] = s.inclination_deg;
  point["distance_m"] = s.distance_m;
  point["aim_sd_deg"] = s.aim_sd_deg;
  point["duration_s"] = 1000.0;
  behaviour["point"] = point;
  root["behaviour"] = behaviour;
  root["duration_s"] = 2000.0;
  const QString path = dir_.filePath("pointing.json");
  QFile out(path);
  if (!out.open(QIODevice::WriteOnly))
    throw std::runtime_error("cannot write " + path.toStdString());
  out.write(QJsonDocument(root).toJson());
  out.close();

  VisionSceneOptions o;
  o.scenario = path.toStdString();
  o.seed = s.seed;
  o.settle_s = 0.0;
  scene_ = std::make_unique<VisionScene>(o);
  sim::SimWorld& world = scene_->world();
  const Eigen::Vector3d target = targetCentre();
  const Eigen::Vector3d shoulder = world.scenario().human.T_world_human *
                                   sim::human::shoulder(world.scenario().human.active_arm,
                                                        world.scenario().human.shoulder_height_m);
  Eigen::Vector3d along = target - shoulder;  // horizontal pointing direction
  along.z() = 0.0;
  along.normalize();
  if (s.distractor_id) {
    for (const auto& object : world.objects()) {
      if (object->spec().id != *s.distractor_id)
        continue;
      Eigen::Isometry3d T = object->T_world_object();
      const Eigen::Vector3d p = target + s.distractor_beyond_m * along;
      T.translation() =
          Eigen::Vector3d(p.x(), p.y(), sim::kTableTopZ + object->spec().size_m.z() / 2 + 1e-4);
      object->body().resetPose(T);
      distractor_ = object.get();
    }
    if (distractor_ == nullptr)
      throw std::runtime_error("distractor id not on the table");
  }
  scene_->step(s.settle_s);
  // Level camera on the robot's side of the pointing plane, looking across the line.
  const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(along).normalized();
  const Eigen::Vector3d look = target - 0.12 * along + Eigen::Vector3d(0, 0, 0.04);
  Eigen::Vector3d eye = look + 0.55 * side;
  if (eye.norm() > (look - 0.55 * side).norm())
    eye = look - 0.55 * side;  // the side nearer the robot base
  T_world_camera_ = opticalLookAt(eye, look);
}

Eigen::Vector2d PointingScene::px(const Eigen::Vector3d& p_world) const {
  return kinectIntrinsics().project(T_world_camera_.inverse() * p_world);
}

Eigen::Vector2d PointingScene::targetPx() const {
  return px(targetCentre());
}

Eigen::Vector2d PointingScene::indexTipPx() const {
  return px(scene_->world().human().p_world_index_tip());
}

}  // namespace handover::test
