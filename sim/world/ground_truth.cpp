#include "sim/world/ground_truth.h"

#include <QJsonArray>

#include "sim/world/sim_world.h"

namespace handover::sim {
namespace {

template <typename Vector>
QJsonArray array(const Vector& v) {
  QJsonArray a;
  for (Eigen::Index i = 0; i < v.size(); ++i)
    a.append(static_cast<double>(v[i]));
  return a;
}

QJsonObject contactJson(const Contact& c) {
  return {{"a", QString::fromStdString(c.a->name)},
          {"b", QString::fromStdString(c.b->name)},
          {"force_n", c.normal_force_n},
          {"point_world", array(c.point_world)}};
}

}  // namespace

QJsonObject poseJson(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return {{"p", array(Eigen::Vector3d(T.translation()))},
          {"q", QJsonArray{q.w(), q.x(), q.y(), q.z()}}};
}

QJsonObject groundTruthJson(const SimWorld& world) {
  const SimArm& arm = world.arm();
  QJsonObject robot{{"q", array(arm.q())},
                    {"qd", array(arm.qd())},
                    {"T_world_tcp", poseJson(arm.T_world_tcp())},
                    {"T_world_camera", poseJson(arm.T_world_camera())},
                    {"gripper_width_m", arm.gripperWidth()},
                    {"gripper_force_n", arm.gripperForce()},
                    {"wrist_wrench_true", array(arm.trueWristWrench())},
                    {"wrist_wrench_measured", array(arm.wristWrench())}};

  const HumanBody& human = world.human();
  const HumanIntent& intent = world.humanIntent();
  QJsonObject human_json{
      {"activity",
       QString::fromUtf8(intent.activity.data(), static_cast<qsizetype>(intent.activity.size()))},
      {"T_world_human", poseJson(human.T_world_human())},
      {"T_world_palm", poseJson(human.T_world_palm())},
      {"T_world_head", poseJson(human.T_world_head())},
      {"T_world_face", poseJson(human.T_world_face())},
      {"T_world_torso", poseJson(human.T_world_torso())},
      {"closure", human.closure()},
      {"holds_object_id", human.held() ? QJsonValue(human.held()->spec().id) : QJsonValue()},
      {"torso_lean_m", intent.torso_lean_m},
      {"head_yaw_rad", intent.head_yaw_rad},
      {"fingers_across_grasp_area", intent.fingers_across_grasp_area},
      {"pointing_at_object_id",
       intent.pointing ? QJsonValue(intent.point_object_id) : QJsonValue()}};

  QJsonArray objects;
  for (const auto& object : world.objects()) {
    objects.append(QJsonObject{{"id", object->spec().id},
                               {"name", QString::fromStdString(object->spec().name)},
                               {"T_world_object", poseJson(object->T_world_object())}});
  }
  QJsonArray contacts;
  for (const Contact& c : world.contacts().current())
    contacts.append(contactJson(c));

  // Where the task object is for the eye-in-hand camera: the reference for vision tests.
  const Eigen::Vector3d p_camera =
      arm.T_world_camera().inverse() * world.taskObject().T_world_object().translation();
  QJsonObject task_object{{"id", world.taskObject().spec().id}, {"p_camera", array(p_camera)}};
  if (p_camera.z() > 0)
    task_object["pixel"] = array(kinectIntrinsics().project(p_camera));

  return {{"t_s", world.time_s()},
          {"scenario", QString::fromStdString(world.scenario().name)},
          {"seed", QString::number(world.seed())},
          {"robot", robot},
          {"human", human_json},
          {"objects", objects},
          {"task_object", task_object},
          {"contacts", contacts},
          {"max_human_contact_force_n", world.contacts().maxHumanContactForce()}};
}

}  // namespace handover::sim
